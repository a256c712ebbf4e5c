// `spectral render` of a path-traced scene: the standard-error image beside the output, the
// printed mean relative standard error, the k_d > 1 error with no output written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "path_test_util.h"
#include "spectral/io/exr_output.h"
#include "spectral/scene/scene_loader.h"
#include "tests/support/run_program.h"

namespace fs = std::filesystem;
using namespace spectral;

namespace {

const std::string kProgram = std::string(SPECTRAL_BINARY_DIR) + "/bin/spectral";

// A floor under a quad area light with its emitting stand-in, seen from above the floor.
std::string scene(double kd) {
  return R"({"camera": {"position": [0, 1.5, -2], "look_at": [0, 0, 0], "resolution": [16, 12]},
 "materials": {"floor": {"model": "lambert", "kd": )" + std::to_string(kd) + R"(},
               "lamp": {"model": "lambert", "emission": 0.3183}},
 "lights": [{"type": "area", "shape": "quad", "corner": [-0.5, 2, -0.5], "edge1": [1, 0, 0], "edge2": [0, 0, 1], "M": 1}],
 "objects": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"},
             {"type": "quad", "corner": [-0.5, 2, -0.5], "edge1": [1, 0, 0], "edge2": [0, 0, 1], "material": "lamp"}],
 "render": {"algorithm": "path", "spp": 8, "max_depth": 4}})";
}

class PathCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kProgram)) GTEST_FAIL() << kProgram << " is missing: build the 'spectral' target first";
    dir_ = fs::temp_directory_path() / ("spectral_path_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& n) const { return (dir_ / n).string(); }
  fs::path dir_;
};

}  // namespace

TEST_F(PathCli, WritesTheStandardErrorBesideTheImageAndPrintsItsMean) {
  std::ofstream(path("s.json")) << scene(0.5);
  const auto o = spectral::test::runProgram(kProgram + " render " + path("s.json") + " -o " + path("out.exr"));
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.err.find("standard error: mean relative"), std::string::npos) << o.err;
  ASSERT_TRUE(fs::exists(path("out.stderr.exr")));
  const RgbExrImage e = readRgbExr(path("out.stderr.exr"));
  ASSERT_EQ(e.rgb.width, 16);
  ASSERT_EQ(e.rgb.height, 12);
  // The file holds the library's σ of the same render (same options, same seed).
  const Scene s = loadScene(path("s.json"));
  RenderOptions opt = RenderOptions::fromScene(s.render);
  opt.progress = false;
  Renderer r(s, opt);
  const Film film = r.render();
  ASSERT_TRUE(film.options().moments);  // "path" keeps the second moments
  const auto errors = std::make_unique<PixelErrorFilm>(film);
  double sum = 0.0;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 16; ++x) {
      const Imath::V3d sigma = errors->standardError(x, y);
      for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(e.rgb.at(x, y, c), static_cast<float>(sigma[c])) << x << "," << y;
      sum += sigma.y;
    }
  EXPECT_GT(sum, 0.0);
  // --stderr-exr names it instead.
  const auto o2 = spectral::test::runProgram(kProgram + " render " + path("s.json") + " -o " + path("b.exr") + " -q --stderr-exr " +
                                             path("sigma.exr"));
  ASSERT_EQ(o2.status, 0) << o2.err;
  EXPECT_TRUE(fs::exists(path("sigma.exr")));
  EXPECT_FALSE(fs::exists(path("b.stderr.exr")));
}

TEST_F(PathCli, ReflectanceAboveOneFailsNamingFileAndKeyAndWritesNothing) {
  std::ofstream(path("s.json")) << scene(1.5);
  const auto o = spectral::test::runProgram(kProgram + " render " + path("s.json") + " -o " + path("out.exr"));
  EXPECT_NE(o.status, 0);
  EXPECT_NE(o.err.find("s.json"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("/materials/floor/kd"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(path("out.exr")));
  EXPECT_FALSE(fs::exists(path("out.stderr.exr")));
}
