// `spectral ior`: the built program's valid ranges and wavelength limits.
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

namespace fs = std::filesystem;

namespace {

using spectral::test::Outcome;

const std::string kProgram = std::string(SPECTRAL_BINARY_DIR) + "/bin/spectral";

Outcome run(const std::string& args) { return spectral::test::runProgram(kProgram + " ior " + args); }

class CliIor : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kProgram)) GTEST_FAIL() << kProgram << " is missing: build the 'spectral' target first";
  }
};

// sellmeier:1,2 is n² = 1 + λ²/(λ² − 2) (λ in µm): n² = 0 at λ = 1 µm, a pole at √2 µm, so n is
// real below 1000 nm and above 1414.21 nm only. It used to claim "valid ≥ 0 nm" and then fail at
// 1000 nm. The edges are bisected to 1e-12 relative: 1e-6 nm is far more than that.
TEST_F(CliIor, SellmeierWithAPoleStatesWhereNIsReal) {
  Outcome r = run("sellmeier:1,2 --wavelength 500 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& parts = j["real_ranges_nm"];
  ASSERT_EQ(parts.size(), 2u) << parts.dump();
  EXPECT_DOUBLE_EQ(parts[0][0].get<double>(), 1.0);
  EXPECT_NEAR(parts[0][1].get<double>(), 1000.0, 1e-6);
  EXPECT_NEAR(parts[1][0].get<double>(), 1000.0 * std::sqrt(2.0), 1e-6);
  EXPECT_DOUBLE_EQ(parts[1][1].get<double>(), 100000.0);

  r = run("sellmeier:1,2 --wavelength 500");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("valid:      1–1000 nm, 1414.21–100000 nm (where n is real"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("≥ 0 nm"), std::string::npos) << r.out;

  for (const char* nm : {"1000", "1200"}) {
    r = run(std::string("sellmeier:1,2 --wavelength ") + nm);
    EXPECT_EQ(r.status, 1) << nm;
    EXPECT_NE(r.err.find("no real index of refraction"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("1–1000 nm, 1414.21–100000 nm"), std::string::npos) << r.err;
  }
  // A model real everywhere keeps its stated range.
  r = run("N-BK7 --wavelength 587.56");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("valid:      300–2500 nm\n"), std::string::npos) << r.out;
}

// --wavelength 1e39 only warned; outside 1–100000 nm it is a usage error now.
TEST_F(CliIor, WavelengthOutsideTheSaneRangeIsAUsageError) {
  for (const char* nm : {"1e39", "0.5", "100001", "nan"}) {
    const Outcome r = run(std::string("N-BK7 --wavelength ") + nm);
    EXPECT_EQ(r.status, 2) << nm << ": " << r.err;
    EXPECT_EQ(r.out, "") << nm;
    EXPECT_NE(r.err.find("--wavelength must be from 1 to 100000 nm"), std::string::npos) << nm << ": " << r.err;
  }
  EXPECT_EQ(run("1.5 --wavelength 100000").status, 0);  // the limits themselves are in
}

}  // namespace
