// `spectral color`: the built program's JSON output for known cases, and its errors.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/support/run_program.h"

#include "spectral/color/colorimetry.h"

namespace fs = std::filesystem;

namespace {

using spectral::test::Outcome;

const std::string kProgram = std::string(SPECTRAL_BINARY_DIR) + "/bin/spectral";

Outcome run(const std::string& args) { return spectral::test::runProgram(kProgram + " color " + args); }

class CliColor : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kProgram)) GTEST_FAIL() << kProgram << " is missing: build the 'spectral' target first";
  }
};

// The perfect reflector (R = 1, i.e. illuminant E as a reflectance) under D65: Y = 100, the D65
// white's chromaticity, Lab (100, 0, 0), linear sRGB (1, 1, 1) and 8-bit (255, 255, 255).
TEST_F(CliColor, PerfectReflectorUnderD65) {
  const Outcome r = run("1 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"XYZ", "xyY", "Lab", "linear_srgb", "srgb8"}) ASSERT_TRUE(j.contains(k)) << k;
  EXPECT_NEAR(j["XYZ"][1].get<double>(), 100.0, 1e-9);
  EXPECT_NEAR(j["xyY"][0].get<double>(), 0.31270, 2e-5);
  EXPECT_NEAR(j["xyY"][1].get<double>(), 0.32900, 2e-5);
  EXPECT_NEAR(j["xyY"][2].get<double>(), 100.0, 1e-9);
  EXPECT_NEAR(j["Lab"][0].get<double>(), 100.0, 1e-9);
  EXPECT_NEAR(j["Lab"][1].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(j["Lab"][2].get<double>(), 0.0, 1e-9);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(j["linear_srgb"][i].get<double>(), 1.0, 1e-9);
    EXPECT_EQ(j["srgb8"][i].get<int>(), 255);
  }
  EXPECT_TRUE(j["in_gamut"].get<bool>());
}

// Under illuminant A the white is adapted (Bradford) to the sRGB white: still (255, 255, 255) and
// Lab (100, 0, 0); the XYZ is A's white (x, y = 0.44758, 0.40745).
TEST_F(CliColor, PerfectReflectorUnderAIsAdaptedToWhite) {
  const Outcome r = run("E --illuminant A --json");  // E as a reflectance is constant 100
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("not a physical reflectance"), std::string::npos) << r.err;
  const Outcome r1 = run("E*0.01 --illuminant A --json");
  ASSERT_EQ(r1.status, 0) << r1.err;
  EXPECT_EQ(r1.err, "");
  const auto j = nlohmann::json::parse(r1.out);
  EXPECT_NEAR(j["xyY"][0].get<double>(), 0.44758, 2e-5);
  EXPECT_NEAR(j["xyY"][1].get<double>(), 0.40745, 2e-5);
  EXPECT_NEAR(j["Lab"][0].get<double>(), 100.0, 1e-6);
  EXPECT_NEAR(j["Lab"][1].get<double>(), 0.0, 1e-6);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(j["srgb8"][i].get<int>(), 255);
}

// A 18 % grey under D65: Y = 18, L* = 116·0.18^(1/3) − 16 = 49.4961, sRGB 8-bit
// 255·(1.055·0.18^(1/2.4) − 0.055) = 117.6 → 118 on all channels.
TEST_F(CliColor, GreyCard) {
  const Outcome r = run("0.18 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["XYZ"][1].get<double>(), 18.0, 1e-6);
  EXPECT_NEAR(j["Lab"][0].get<double>(), 116.0 * std::cbrt(0.18) - 16.0, 1e-5);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(j["srgb8"][i].get<int>(), 118);
}

TEST_F(CliColor, EmissionOfABlackbody) {
  const Outcome r = run("blackbody:6500 --emission --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["XYZ"][1].get<double>(), 100.0, 1e-9);
  EXPECT_NEAR(j["CCT_K"].get<double>(), 6500.0, 0.5);
  EXPECT_NEAR(j["Duv"].get<double>(), 0.0, 1e-6);
  // 683 lm/W · Σ B(λ)·ȳ(λ)·5 nm: the library's value, in cd/m².
  EXPECT_NEAR(j["luminance_cd_m2"].get<double>() / spectral::luminance(spectral::Spectrum::blackbody(6500.0f)), 1.0,
              1e-12);
  // Far from the locus there is no CCT.
  const Outcome g = run("samples:520=1,525=1 --emission --json");
  ASSERT_EQ(g.status, 0) << g.err;
  const auto jg = nlohmann::json::parse(g.out);
  EXPECT_TRUE(jg["CCT_K"].is_null());
  EXPECT_FALSE(jg["in_gamut"].get<bool>());  // a spectral green is outside the sRGB gamut
}

TEST_F(CliColor, TextOutput) {
  const Outcome r = run("D65*0.005 --illuminant F11");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* k : {"XYZ", "xyY", "Lab", "linear sRGB", "sRGB 8-bit"})
    EXPECT_NE(r.out.find(k), std::string::npos) << k << "\n" << r.out;
}

TEST_F(CliColor, Errors) {
  Outcome r = run("1 --illuminant D56x");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("spectral: error: unknown illuminant 'D56x'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("known: A, D50"), std::string::npos) << r.err;

  r = run("1 --illuminant F13");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("did you mean 'F1"), std::string::npos) << r.err;

  r = run("1 --observer 1976");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown observer '1976'"), std::string::npos) << r.err;

  const fs::path bad = fs::temp_directory_path() / ("spectral_cli_bad_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(bad) << "nm,v\n400,0.5\n500,x\n";
  r = run(bad.string() + " --json");
  fs::remove(bad);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(bad.string() + ":3:"), std::string::npos) << r.err;

  r = run("0 --emission");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no positive luminance"), std::string::npos) << r.err;

  // Issue 9: a negative spectrum printed a negative XYZ and exited 0.
  for (const char* spec : {"-1", "-- -1", "-1 --emission", "samples:400=1,700=-1"}) {
    r = run(spec);
    EXPECT_EQ(r.status, 1) << spec;
    EXPECT_EQ(r.out, "") << spec;
    EXPECT_NE(r.err.find("a spectrum cannot be negative"), std::string::npos) << spec << ": " << r.err;
  }
}

}  // namespace
