// The `compare images` program: exit codes for pass, fail, error and usage; the files it writes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "compare/lib/image_metrics.h"

namespace {

namespace fs = std::filesystem;
using namespace spectral::compare;

// One folder per process: ctest runs each test in its own process, several at once.
const fs::path kDir = fs::path(SPECTRAL_BINARY_DIR) / "test-compare-cli" / std::to_string(::getpid());
const std::string kCompare = std::string(SPECTRAL_BINARY_DIR) + "/bin/compare";

// Runs the program through the shell with its output captured in files; returns the exit status.
int run(const std::string& args, std::string* out = nullptr) {
  const fs::path o = kDir / "stdout.txt", e = kDir / "stderr.txt";
  const std::string cmd = "'" + kCompare + "' " + args + " >'" + o.string() + "' 2>'" + e.string() + "'";
  const int status = std::system(cmd.c_str());
  if (out) {
    std::ifstream in(o), err(e);
    *out = std::string(std::istreambuf_iterator<char>(in), {}) + std::string(std::istreambuf_iterator<char>(err), {});
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A path in single quotes for the shell. Appended rather than written "'" + path + "'": g++ 12
// warns falsely (-Wrestrict, GCC PR 105329) on `const char* + std::string&&` inlined here.
std::string quoted(const fs::path& p) {
  std::string q = "'";
  q.append(p.string()).append("'");
  return q;
}

class CompareCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::create_directories(kDir);
    RgbImage a(24, 16), b(24, 16), small(8, 8);
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 24; ++x)
        for (int c = 0; c < 3; ++c) a.pixel(x, y)[c] = 0.05f + 0.9f * static_cast<float>(x + c) / 26.0f;
    b = a;
    // B: a few pixels off by a visible amount (ΔE00 ≈ 8 there), the rest identical.
    for (int x = 0; x < 6; ++x) b.pixel(x, 3)[0] *= 1.5f;
    writeRgbImage((kDir / "a.exr").string(), a);
    writeRgbImage((kDir / "b.exr").string(), b);
    writeRgbImage((kDir / "small.exr").string(), small);
  }
  static void TearDownTestSuite() {
    if (::testing::UnitTest::GetInstance()->failed_test_count() == 0) fs::remove_all(kDir);  // keep a failure's files
  }
  std::string a = quoted(kDir / "a.exr"), b = quoted(kDir / "b.exr");
};

TEST_F(CompareCli, IdenticalImagesPass) {
  std::string out;
  EXPECT_EQ(run("images " + a + " " + a + " --max-mean-de 0.001 --max-p99-de 0.001", &out), 0) << out;
  EXPECT_NE(out.find("agreement: PASS"), std::string::npos) << out;
}

TEST_F(CompareCli, MissedAgreementExitsThree) {
  std::string out;
  // 6 of 384 pixels differ: mean ΔE00 ≈ 0.1 and p99 ≈ 7 (the 1.6 % of pixels above p99's rank).
  EXPECT_EQ(run("images " + a + " " + b + " --max-mean-de 1 --max-p99-de 3", &out), 3) << out;
  EXPECT_NE(out.find("FAIL"), std::string::npos) << out;
  EXPECT_EQ(run("images " + a + " " + b + " --max-mean-de 1"), 0);  // the mean alone is met
  EXPECT_EQ(run("images " + a + " " + b), 0);                       // no limit: nothing to miss
  EXPECT_EQ(run("images " + a + " " + b + " --max-de 2"), 3);
}

TEST_F(CompareCli, WritesReportAndMetrics) {
  const fs::path out = kDir / "report";
  fs::remove_all(out);
  EXPECT_EQ(run("images " + a + " " + b + " -o '" + out.string() + "' --threshold 1.5 --max-p99-de 3 -q"), 3);
  ASSERT_TRUE(fs::exists(out / "index.html"));
  std::ifstream in(out / "metrics.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["width"], 24);
  EXPECT_EQ(j["delta_e2000"]["threshold"], 1.5);
  EXPECT_NEAR(j["delta_e2000"]["fraction_over"].get<double>(), 6.0 / 384.0, 1e-12);
  EXPECT_FALSE(j["verdict"]["pass"].get<bool>());
  EXPECT_GT(fs::file_size(out / "index.html"), 1000u);
}

TEST_F(CompareCli, ErrorsExitOneAndWriteNothing) {
  const fs::path out = kDir / "never";
  fs::remove_all(out);
  std::string msg;
  EXPECT_EQ(run("images " + a + " '" + (kDir / "small.exr").string() + "' -o '" + out.string() + "'", &msg), 1);
  EXPECT_NE(msg.find("compare: error: images differ in size"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run("images " + a + " '" + (kDir / "missing.exr").string() + "'", &msg), 1);
  EXPECT_NE(msg.find("missing.exr"), std::string::npos) << msg;
  EXPECT_EQ(run("images " + a + " " + a + " --space nowhere", &msg), 1);
  EXPECT_NE(msg.find("unknown colour space"), std::string::npos) << msg;
}

TEST_F(CompareCli, UsageErrorsExitTwo) {
  EXPECT_EQ(run("images " + a), 2);                                 // B missing
  EXPECT_EQ(run("images " + a + " " + a + " --max-mean-de -1"), 2);  // negative limit
  EXPECT_EQ(run("frobnicate"), 2);
  EXPECT_EQ(run(""), 2);
  EXPECT_EQ(run("--help"), 0);
}

}  // namespace

// `compare translate`: the generated POV-Ray scene and its fidelity table, no render.
TEST_F(CompareCli, TranslateWritesThePovSceneAndItsFidelityTable) {
  const fs::path pov = kDir / "spot.pov";
  std::string out;
  ASSERT_EQ(run("translate '" + std::string(SPECTRAL_SOURCE_DIR) + "/refscenes/spot.json' -o '" + pov.string() + "'", &out),
            0)
      << out;
  std::ifstream in(pov);
  const std::string sdl(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(sdl.find("#version 3.7;"), std::string::npos);
  EXPECT_NE(sdl.find("spotlight"), std::string::npos);
  EXPECT_NE(out.find("radius = falloff = α, tightness = c_s"), std::string::npos) << out;
  EXPECT_NE(out.find("+W160 +H120"), std::string::npos) << out;
  // A scene file with an error: exit 1, a message naming the file, no .pov written.
  const fs::path bad = kDir / "bad.json", badPov = kDir / "bad.pov";
  std::ofstream(bad) << "{\"camera\": {\"fov\": \"wide\"}}";
  EXPECT_EQ(run("translate '" + bad.string() + "' -o '" + badPov.string() + "'", &out), 1);
  EXPECT_NE(out.find("bad.json"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(badPov));
}
