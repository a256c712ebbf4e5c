// `spectral render`: the built program on a scene file, its outputs, determinism and errors.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "spectral/io/color_pipeline.h"
#include "tests/support/run_program.h"
#include "spectral/io/exr_output.h"
#include "spectral/io/spectral_exr.h"
#include "spectral/render/renderer.h"
#include "spectral/scene/scene_loader.h"

namespace fs = std::filesystem;
using namespace spectral;

namespace {

const std::string kProgram = std::string(SPECTRAL_BINARY_DIR) + "/bin/spectral";

// The issue's example scene, smaller and with fewer samples so the test is quick.
const char* kScene = R"({"camera": {"position": [0, 1, -5], "look_at": [0, 1, 0], "up": [0, 1, 0], "fov": 40,
            "resolution": [40, 30]},
 "spectra": {"warm": {"blackbody": 3200}},
 "materials": {"red": {"model": "phong", "ka": {"rgb": [0.5, 0.1, 0.1]},
                       "kd": {"rgb": [0.5, 0.1, 0.1]}, "ks": 0.3, "m": 40}},
 "lights": [{"type": "ambient", "Ea": {"illuminant": "D65", "scale": 0.05}},
            {"type": "point", "position": [2, 4, -3], "I": "warm", "attenuation": [0, 0, 1]}],
 "objects": [{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "red"},
             {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": {"kd": 0.8}}],
 "render": {"wavelengths": 8, "spp": 3, "seed": 1}})";

struct Outcome {
  int status = -1;
  std::string err;
};

class CliRender : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kProgram)) GTEST_FAIL() << kProgram << " is missing: build the 'spectral' target first";
    dir_ = fs::temp_directory_path() / ("spectral_cli_render_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "scene.json") << kScene;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  Outcome run(const std::string& args) const {
    Outcome r;
    const spectral::test::Outcome o = spectral::test::runProgram(kProgram + " render " + args);
    r.status = o.status;
    r.err = o.err;
    return r;
  }

  fs::path dir_;
};

}  // namespace

TEST_F(CliRender, WritesAllThreeOutputsMatchingTheLibrary) {
  const Outcome r = run(path("scene.json") + " -o " + path("out/a.exr") + " --png " + path("out/a.png") +
                        " --spectral-exr " + path("out/s.exr") + " --threads 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // not a terminal: no progress bar, no summary
  ASSERT_TRUE(fs::exists(path("out/a.png")));
  const RgbExrImage exr = readRgbExr(path("out/a.exr"));
  ASSERT_EQ(exr.rgb.width, 40);
  ASSERT_EQ(exr.rgb.height, 30);

  // The same render through the library, with the scene file's settings: the file holds it.
  const Scene scene = loadScene(path("scene.json"));
  RenderOptions o = RenderOptions::fromScene(scene.render);
  o.progress = false;
  ImageBuffer xyz = Renderer(scene, o).render().xyzImage();
  ColorOptions co;
  co.workingSpace = scene.render.colorSpace;
  co.sceneWhite = "none";
  ColorPipeline(co).toWorkingSpace(xyz);
  double maxValue = 0;
  for (size_t i = 0; i < xyz.data.size(); ++i) {
    ASSERT_TRUE(std::isfinite(exr.rgb.data[i]));
    EXPECT_NEAR(exr.rgb.data[i], xyz.data[i], 1e-6 * (1 + std::fabs(xyz.data[i])));  // float32 EXR of the same floats
    maxValue = std::max(maxValue, static_cast<double>(exr.rgb.data[i]));
  }
  EXPECT_GT(maxValue, 0.05);  // something is lit

  const SpectralExrImage spec = readSpectralExr(path("out/s.exr"));
  EXPECT_EQ(spec.wavelengthsNm.size(), 47u);  // 10 nm bins by default
  EXPECT_NEAR(spec.wavelengthsNm.front(), 365.0, 1e-9);
}

TEST_F(CliRender, SameSeedSameFileWhateverTheThreads) {
  ASSERT_EQ(run(path("scene.json") + " -o " + path("t1.exr") + " --threads 1").status, 0);
  ASSERT_EQ(run(path("scene.json") + " -o " + path("t2.exr") + " --threads 2").status, 0);
  ASSERT_EQ(run(path("scene.json") + " -o " + path("s2.exr") + " --threads 2 --seed 2").status, 0);
  const auto a = readRgbExr(path("t1.exr")), b = readRgbExr(path("t2.exr")), c = readRgbExr(path("s2.exr"));
  EXPECT_EQ(a.rgb.data, b.rgb.data);
  EXPECT_NE(a.rgb.data, c.rgb.data);
}

TEST_F(CliRender, OptionsOverrideTheSceneFile) {
  // --spp 1 --wavelengths 16 --sampling even --pixel center reproduces the library render with
  // those options, not the file's.
  ASSERT_EQ(run(path("scene.json") + " -o " + path("o.exr") + " --spp 1 --wavelengths 16 --sampling even --pixel center")
                .status,
            0);
  const Scene scene = loadScene(path("scene.json"));
  RenderOptions o = RenderOptions::fromScene(scene.render);
  o.spp = 1;
  o.wavelengths = 16;
  o.sampling = WavelengthSampling::Even;
  o.pixelSampling = PixelSampling::Center;
  o.progress = false;
  ImageBuffer xyz = Renderer(scene, o).render().xyzImage();
  ColorOptions co;
  co.sceneWhite = "none";
  ColorPipeline(co).toWorkingSpace(xyz);
  const auto exr = readRgbExr(path("o.exr"));
  for (size_t i = 0; i < xyz.data.size(); ++i)
    ASSERT_NEAR(exr.rgb.data[i], xyz.data[i], 1e-6 * (1 + std::fabs(xyz.data[i])));
}

TEST_F(CliRender, BadInputFailsCleanlyWithoutOutput) {
  std::ofstream(path("bad.json")) << R"({"camera": {"positon": [0, 1, -5]}})";
  const Outcome r = run(path("bad.json") + " -o " + path("bad.exr"));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.rfind("spectral: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("bad.exr")));

  const Outcome ext = run(path("scene.json") + " -o " + path("x.png"));
  EXPECT_EQ(ext.status, 1);
  EXPECT_NE(ext.err.find(".exr"), std::string::npos) << ext.err;

  const Outcome view = run(path("scene.json") + " -o " + path("v.exr") + " --png " + path("v.png") + " --view Nope");
  EXPECT_EQ(view.status, 1);
  EXPECT_FALSE(fs::exists(path("v.exr")));  // the colour pipeline is checked before rendering
  EXPECT_FALSE(fs::exists(path("v.png")));

  EXPECT_NE(run(path("scene.json") + " -o " + path("w.exr") + " --wavelengths 5").status, 0);
  EXPECT_FALSE(fs::exists(path("w.exr")));
}
