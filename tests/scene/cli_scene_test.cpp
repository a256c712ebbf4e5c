// Every command that loads a scene (spectral render, spectral info, compare run, compare
// translate) on hostile scenes: a located error on stderr, exit 1, no output file,
// and no crash (a crash would give a signal, not exit 1) or hang (each run has a time limit).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/run_program.h"
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::string kBin = std::string(SPECTRAL_BINARY_DIR) + "/bin/";

struct Outcome {
  int status = -1;
  std::string err;
};

class CliScene : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kBin + "spectral")) GTEST_FAIL() << kBin << "spectral is missing: build the 'spectral' target first";
    dir_ = fs::temp_directory_path() / ("spectral_cli_scene_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }

  // `timeout` ends a hang (exit 124) well before ctest's own limit.
  Outcome run(const std::string& program, const std::string& args) const {
    Outcome r;
    const spectral::test::Outcome o = spectral::test::runProgram("timeout 60 " + kBin + program + " " + args);
    r.status = o.status;
    r.err = o.err;
    return r;
  }

  // Every command that loads `scene` fails with exit 1 and a message holding `part`.
  void expectEveryCommandFails(const std::string& scene, const std::string& part) const {
    struct Command {
      std::string program, args;
    };
    std::vector<Command> commands{{"spectral", "info " + scene},
                                  {"spectral", "render " + scene + " -o " + (dir_ / "out.exr").string() + " --quiet"}};
    if (fs::exists(kBin + "compare")) {
      commands.push_back({"compare", "run " + scene + " -o " + (dir_ / "report").string() + " --quiet"});
      commands.push_back({"compare", "translate " + scene + " -o " + (dir_ / "out.pov").string()});
    }
    for (const Command& c : commands) {
      SCOPED_TRACE(c.program + " " + c.args);
      const Outcome r = run(c.program, c.args);
      EXPECT_EQ(r.status, 1) << r.err;
      EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    }
    EXPECT_FALSE(fs::exists(dir_ / "out.exr"));
    EXPECT_FALSE(fs::exists(dir_ / "out.pov"));
  }

  fs::path dir_;
};

}  // namespace

// Defect 10: `info` exited 0 on "white": 0, and `render` failed without a position.
TEST_F(CliScene, WhiteWithoutLuminance) {
  const std::string s = write("white.json", R"({"camera": {"resolution": [1, 1]}, "render": {"white": 0}})");
  expectEveryCommandFails(s, s + ":1:56: at /render/white: expected a white with a luminance above 0");
}

// Defect 1: a chain of 5034 named spectra crashed render, info and compare run (stack overflow).
TEST_F(CliScene, LongChainOfNamedSpectra) {
  std::string t = R"({"camera": {"resolution": [1, 1]}, "spectra": {)";
  for (int i = 0; i < 5033; ++i) t += "\"s" + std::to_string(i) + "\": {\"spectrum\": \"s" + std::to_string(i + 1) + "\"}, ";
  t += R"("s5033": 0.5}, "render": {"spp": 1}})";
  const std::string s = write("chain.json", t);
  expectEveryCommandFails(s, "at /spectra/s63/spectrum: spectrum 's64' is reached through a chain of more than 64");
}

// Defect 3: /dev/zero was read for ever.
TEST_F(CliScene, NotARegularFile) {
  expectEveryCommandFails("/dev/zero", "/dev/zero: cannot read the scene file: it is not a regular file");
}

// Defect 7: what follows a NUL byte was ignored.
TEST_F(CliScene, NulByteAfterTheScene) {
  const std::string s =
      write("nul.json", std::string(R"({"camera": {"resolution": [1, 1]}})") + std::string(1, '\0') + " garbage {{{");
  expectEveryCommandFails(s, s + ":1:35: JSON syntax error: unexpected NUL byte (0x00)");
}
