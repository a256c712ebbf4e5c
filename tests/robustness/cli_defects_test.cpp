// Regression tests of the defects a hostile test found, each on the built program: --threads bound, overflow to
// NaN, a failed run destroying the previous output, --seed range, a camera far away, and the
// compare tool's POV-Ray program, time limit and missing image.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

#include "cli_harness.h"
#include "spectral/io/exr_output.h"
#include "spectral/io/spectral_exr.h"

namespace {

using namespace robustness;
using spectral::readRgbExr;
using spectral::readSpectralExr;

// A sphere lit by a point light of intensity I (a spectrum in JSON), kd a lifted RGB colour.
std::string sceneLitBy(const std::string& intensity, const std::string& kd = R"({"rgb": [0.5, 0.1, 0.1]})",
                       const std::string& position = "[0, 1, -5]") {
  return R"({"camera": {"position": )" + position + R"(, "look_at": [0, 1, 0], "up": [0, 1, 0], "fov": 40,
             "resolution": [16, 12]},
 "materials": {"red": {"model": "phong", "kd": )" + kd + R"(, "ks": 0.3, "m": 40}},
 "lights": [{"type": "point", "position": [2, 4, -3], "I": )" + intensity + R"(}],
 "objects": [{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "red"}],
 "render": {"spp": 2, "seed": 1}})";
}

class CliDefects : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(kSpectral)) << kSpectral << " is missing: build it first";
    dir_ = fs::temp_directory_path() / ("spectral_cli_defects_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "work");
    writeBytes(dir_ / "work" / "scene.json", sceneLitBy("10"));
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  RunResult spectral(const std::string& args) { return runIn(dir_ / "work", kSpectral, args, dir_ / "stderr.txt"); }
  RunResult compare(const std::string& args) { return runIn(dir_ / "work", kCompare, args, dir_ / "stderr.txt"); }
  fs::path work(const std::string& name) const { return dir_ / "work" / name; }
  fs::path dir_;
};

bool allFinite(const spectral::LargeVector<float>& v) {
  for (float x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// Defect 2: 65,537 threads crashed TBB (SIGSEGV); the bound is a usage error, said in --help.
TEST_F(CliDefects, ThreadsAboveTheMaximumAreAUsageError) {
  const RunResult r = spectral("render scene.json -o a.exr --threads 65537");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("1024"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(work("a.exr")));
  EXPECT_EQ(spectral("render scene.json -o b.exr --threads 1025").status, 2);
  const RunResult ok = spectral("render scene.json -o c.exr --threads 1024");
  EXPECT_EQ(ok.status, 0) << ok.err;
  const RunResult help = spectral("render --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_TRUE(std::regex_search(help.out, std::regex("--threads[^\\n]*1024\\]\\s+render threads, 0 \\(all\\) to 1024"))) << help.out;
}

// Defect 4: I = 1e38 on a lifted-RGB material gave NaN pixels (∞·0 in the film) with exit 0.
TEST_F(CliDefects, AnOverflowingLightSaturatesInsteadOfNaN) {
  for (const std::string& intensity : {std::string("1e38"), std::string(R"({"rgb": [1e38, 1e38, 1e38]})")}) {
    writeBytes(work("big.json"), sceneLitBy(intensity));
    const RunResult r = spectral("render big.json -o big.exr --png big.png --spectral-exr big_s.exr");
    ASSERT_EQ(r.status, 0) << intensity << ": " << r.err;
    const auto exr = readRgbExr(work("big.exr").string());
    EXPECT_TRUE(allFinite(exr.rgb.data)) << intensity;
    float peak = 0;
    for (float v : exr.rgb.data) peak = std::max(peak, v);
    EXPECT_GT(peak, 1e35f) << intensity << ": the lit pixels saturate high, not at 0";
    const auto spec = readSpectralExr(work("big_s.exr").string());
    EXPECT_TRUE(allFinite(spec.spectral.data)) << intensity;
    EXPECT_TRUE(allFinite(spec.rgb.data)) << intensity;
    EXPECT_TRUE(fs::exists(work("big.png")));
  }
  // Flat spectra took another path and were finite before; they stay so.
  writeBytes(work("flat.json"), sceneLitBy("1e38", "0.5"));
  ASSERT_EQ(spectral("render flat.json -o flat.exr").status, 0);
  EXPECT_TRUE(allFinite(readRgbExr(work("flat.exr").string()).rgb.data));
}

// Defect 5: a bad --png or --spectral-exr path failed after the render had replaced the EXR.
TEST_F(CliDefects, AFailedRunLeavesThePreviousOutputsUntouched) {
  ASSERT_EQ(spectral("render scene.json -o pre.exr --png pre.png").status, 0);
  const std::string exr = readBytes(work("pre.exr")), png = readBytes(work("pre.png"));
  for (const std::string& bad : {std::string("--png /proc/x.png"), std::string("--spectral-exr /proc/s.exr"),
                                 std::string("--png pre.png --spectral-exr pre.exr"),
                                 std::string("--png pre.png --spectral-exr /proc/s.exr")}) {
    const RunResult r = spectral("render scene.json -o pre.exr --seed 7 " + bad);
    EXPECT_EQ(r.status, 1) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
    EXPECT_EQ(readBytes(work("pre.exr")), exr) << bad;
    EXPECT_EQ(readBytes(work("pre.png")), png) << bad;
  }
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_ / "work")) names.push_back(e.path().filename().string());
  EXPECT_EQ(names.size(), 3u) << ::testing::PrintToString(names);  // scene.json, pre.exr, pre.png: no temporary
  // A good run replaces both, and they are the new image.
  ASSERT_EQ(spectral("render scene.json -o pre.exr --png pre.png --seed 7").status, 0);
  EXPECT_NE(readBytes(work("pre.exr")), exr);
}

// Defect 12: --seed -1 and 2^64 were accepted (as 2^64 − 1); the range is the scene file's.
TEST_F(CliDefects, SeedOutsideZeroToTwoToThe32IsAUsageError) {
  for (const char* s : {"-1", "18446744073709551616", "18446744073709551615", "4294967296", "1e3", "+5", ""})
    EXPECT_EQ(spectral(std::string("render scene.json -o s.exr --seed '") + s + "'").status, 2) << s;
  EXPECT_FALSE(fs::exists(work("s.exr")));
  ASSERT_EQ(spectral("render scene.json -o max.exr --seed 4294967295").status, 0);
  ASSERT_EQ(spectral("render scene.json -o zero.exr --seed 0").status, 0);
  EXPECT_NE(readBytes(work("max.exr")), readBytes(work("zero.exr")));
}

// Defect 13: a camera at [0, 1, -1e38] was said to have its up vector parallel to the view.
TEST_F(CliDefects, ACameraFarAwayGetsACorrectMessage) {
  writeBytes(work("far.json"), sceneLitBy("10", "0.5", "[0, 1, -1e38]"));
  const RunResult r = spectral("render far.json -o far.exr");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.find("parallel"), std::string::npos) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("far\\.json:[0-9]+:[0-9]+: at /camera/position: [^\\n]*range"))) << r.err;
  // Far, but within the range (the float normalisation used to give the zero vector beyond 1.8e19).
  writeBytes(work("far2.json"), sceneLitBy("10", "0.5", "[0, 1, -1e18]"));
  const RunResult ok = spectral("render far2.json -o far2.exr");
  EXPECT_EQ(ok.status, 0) << ok.err;
}

// Defect 17: compare's POV-Ray program, time limit and missing image.
TEST_F(CliDefects, CompareTimeLimitMustBeAPositiveNumber) {
  ASSERT_TRUE(fs::exists(kCompare));
  for (const char* t : {"-5", "0", "nan", "inf", "abc"}) {
    const RunResult r = compare(std::string("run scene.json -o out --pov-timeout ") + t);
    EXPECT_EQ(r.status, 2) << t << ": " << r.err;
    EXPECT_NE(r.err.find("positive number"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(work("out")));
}

TEST_F(CliDefects, CompareNamesAMissingProgramAsNoSuchFile) {
  const RunResult r = compare("run scene.json -o out --povray /no/such/povray");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("'/no/such/povray': no such file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(work("out"))) << "checked before anything is rendered";
  const RunResult onPath = compare("run scene.json -o out --povray no-such-povray-xyz");
  EXPECT_EQ(onPath.status, 1);
  EXPECT_NE(onPath.err.find("not found on PATH"), std::string::npos) << onPath.err;
}

TEST_F(CliDefects, CompareRunsARelativeProgramFromTheCurrentFolder) {
  // A stand-in for POV-Ray that answers with our own render: the comparison then agrees exactly.
  writeBytes(work("fake_povray.sh"), "#!/bin/sh\ncp ours.exr pov.exr\n");
  fs::permissions(work("fake_povray.sh"), fs::perms::owner_all);
  const RunResult r = compare("run scene.json -o out --povray ./fake_povray.sh -q");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(work("out/index.html")));
}

TEST_F(CliDefects, CompareSaysWhenTheProgramProducedNoImage) {
  writeBytes(work("silent.sh"), "#!/bin/sh\nexit 0\n");
  fs::permissions(work("silent.sh"), fs::perms::owner_all);
  const RunResult r = compare("run scene.json -o out --povray ./silent.sh -q");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(std::regex_search(r.err, std::regex("exited with status 0 but produced no image: expected '[^']*pov\\.exr'")))
      << r.err;
  EXPECT_EQ(r.err.find("failed (exit 0)"), std::string::npos) << r.err;
}

}  // namespace
