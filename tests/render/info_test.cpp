// `spectral info SCENE` and the analysis behind it: which models, lights and effects a scene uses
// and what the renderer skips; the program on a scene file, and its errors.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "spectral/render/scene_analysis.h"
#include "spectral/scene/scene_loader.h"

using namespace spectral;
namespace fs = std::filesystem;

namespace {

const char* kScene = R"({"materials": {
    "grey": {"model": "phong", "kd": 0.5, "ks": 0.2, "m": 20},
    "metal": {"model": "blinn", "ks": 1, "ior": "conductor:0.2,3.5", "distribution": "trowbridge-reitz", "roughness": 0.3},
    "chk": {"model": "lambert", "kd": {"checker": [0.2, 0.8], "scale": 4}}},
  "lights": [{"type": "ambient", "Ea": {"blackbody": 4000, "scale": 0.05}},
             {"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "I": {"blackbody": 4000}, "angle": 30},
             {"type": "area", "shape": "disc", "center": [0, 5, 0], "normal": [0, -1, 0], "radius": 1,
              "M": {"blackbody": 4000, "scale": 3}, "samples": 10}],
  "objects": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "chk"},
              {"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "metal"},
              {"type": "sphere", "center": [2, 1, 0], "radius": 1, "material": "grey"}],
  "fog": {"color": {"blackbody": 4000, "scale": 0.1}, "near": 1, "far": 2, "k_min": 1, "k_max": 1}})";

bool contains(const std::string& s, const std::string& x) { return s.find(x) != std::string::npos; }

}  // namespace

TEST(Info, AnalysisNamesModelsLightsAndSkips) {
  const Scene s = parseScene(kScene, "info.json");
  const SceneAnalysis a = analyseScene(s);
  EXPECT_EQ(a.directLights, 2);
  EXPECT_EQ(a.areaSamples, 12);  // 10 rounded up to 4 × 3
  EXPECT_EQ(a.checkers, 1);
  EXPECT_TRUE(a.fog);
  EXPECT_FALSE(a.fogActive);
  EXPECT_TRUE(a.separable) << a.notSeparable;  // grey, checker of constants, one blackbody shape
  const std::string text = formatAnalysis(s, a);
  for (const char* x : {"phong ×1", "blinn ×1", "lambert ×1", "spot ×1", "area ×1", "ambient ×1", "trowbridge-reitz",
                        "k_d checker", "12 samples (4 × 3)", "k_min = k_max = 1", "outside the cone", "shaded at 1 instead of"})
    EXPECT_TRUE(contains(text, x)) << "missing '" << x << "' in:\n" << text;
}

// The path tracer lights by next-event estimation (path_integrator.h): one shadow ray per
// vertex to each light without an area and to one point of each emitter with an area, not the
// stratified area-light samples and cut-off of the other algorithms.
TEST(Info, PathScenesDescribeNextEventEstimation) {
  const char* scene = R"({"materials": {"white": {"model": "lambert", "kd": 0.7},
      "glow": {"model": "lambert", "kd": 0, "emission": 2}},
    "lights": [{"type": "ambient", "Ea": 0.01},
               {"type": "point", "position": [0, 3, 0], "I": 5},
               {"type": "area", "shape": "disc", "center": [0, 5, 0], "normal": [0, -1, 0], "radius": 1, "M": 3, "samples": 16}],
    "objects": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "white"},
                {"type": "sphere", "center": [2, 1, 0], "radius": 0.5, "material": "glow"}],
    "render": {"algorithm": "path", "max_depth": 4}})";
  Scene s = parseScene(scene, "path.json");
  std::string text = formatAnalysis(s, analyseScene(s));
  for (const char* x : {"one to each of 1 light without an area", "each of 2 emitters with an area", "next-event estimation",
                        "render.light_cutoff does not apply"})
    EXPECT_TRUE(contains(text, x)) << "missing '" << x << "' in:\n" << text;
  EXPECT_FALSE(contains(text, "stratified area-light samples")) << text;
  // The same scene under Whitted keeps the light loop's lines.
  s.render.algorithm = GlobalAlgorithm::Whitted;
  text = formatAnalysis(s, analyseScene(s));
  EXPECT_TRUE(contains(text, "16 stratified area-light samples per point")) << text;
  EXPECT_FALSE(contains(text, "next-event estimation")) << text;
}

TEST(Info, TheProgramPrintsItAndFailsCleanly) {
  const std::string program = std::string(SPECTRAL_BINARY_DIR) + "/bin/spectral";
  if (!fs::exists(program)) GTEST_FAIL() << program << " is missing: build the 'spectral' target first";
  const fs::path dir = fs::temp_directory_path() / ("spectral_info_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "s.json") << kScene;
  std::ofstream(dir / "bad.json") << R"({"lights": [{"type": "spot", "position": [0, 0, 0], "I": 1}]})";
  auto run = [&](const std::string& args, std::string& out) {
    const std::string cmd = program + " info " + args + " >" + (dir / "out.txt").string() + " 2>&1";
    const int st = std::system(cmd.c_str());
    std::ifstream in(dir / "out.txt");
    std::stringstream ss;
    ss << in.rdbuf();
    out = ss.str();
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  };
  std::string out;
  EXPECT_EQ(run((dir / "s.json").string(), out), 0) << out;
  EXPECT_TRUE(contains(out, "the renderer skips:")) << out;
  EXPECT_TRUE(contains(out, "shaded at 1 instead of")) << out;
  EXPECT_EQ(run((dir / "bad.json").string(), out), 1) << out;
  EXPECT_TRUE(contains(out, "spectral: error:")) << out;
  EXPECT_TRUE(contains(out, "bad.json:1:")) << out;  // file and line
  EXPECT_TRUE(contains(out, "direction")) << out;    // what is missing
  fs::remove_all(dir);
}
