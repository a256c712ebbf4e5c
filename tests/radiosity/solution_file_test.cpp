// The radiosity solution file (solution_file.h), the display through the raster hook, and the
// physical-units check of k_d.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "spectral/radiosity/radiosity_frame.h"
#include "spectral/radiosity/solution_file.h"
#include "spectral/radiosity/solver.h"
#include "spectral/scene/scene_error.h"
#include "spectral/scene/scene_loader.h"

namespace spectral::radiosity {
namespace {

namespace fs = std::filesystem;

fs::path tempDir() {
  const fs::path d = fs::temp_directory_path() / ("radiosity_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// A closed furnace box seen from inside: every wall white (ρ = 0.5), emitting L_e = 1.
const char* kFurnace = R"({
 "camera": {"position": [0.5, 0.5, 0.1], "look_at": [0.5, 0.5, 1], "fov": 60, "resolution": [16, 16]},
 "materials": {"wall": {"model": "lambert", "kd": 0.5, "emission": 1}},
 "objects": [
  {"type": "quad", "corner": [0, 0, 0], "edge1": [0, 0, 1], "edge2": [1, 0, 0], "material": "wall"},
  {"type": "quad", "corner": [0, 1, 0], "edge1": [1, 0, 0], "edge2": [0, 0, 1], "material": "wall"},
  {"type": "quad", "corner": [0, 0, 0], "edge1": [1, 0, 0], "edge2": [0, 1, 0], "material": "wall"},
  {"type": "quad", "corner": [0, 0, 1], "edge1": [0, 1, 0], "edge2": [1, 0, 0], "material": "wall"},
  {"type": "quad", "corner": [0, 0, 0], "edge1": [0, 1, 0], "edge2": [0, 0, 1], "material": "wall"},
  {"type": "quad", "corner": [1, 0, 0], "edge1": [0, 0, 1], "edge2": [0, 1, 0], "material": "wall"}],
 "render": {"algorithm": "radiosity", "spp": 1, "sampling": "even", "radiosity": {"max_edge": 0.5, "threshold": 1e-6, "ambient": false}}
})";

fs::path writeText(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p;
}

TEST(RadiositySolutionFile, RoundTripAndDisplayedRadiance) {
  const fs::path dir = tempDir();
  const Scene scene = loadScene(writeText(dir / "furnace.json", kFurnace).string());
  const SolvedScene solved = solveScene(scene, 1);
  const DisplaySolution d = displaySolution(scene, solved.mesh, solved.solution);
  const std::string path = (dir / "solution.json").string();
  writeSolution(path, d);
  const DisplaySolution r = readSolution(path);
  ASSERT_EQ(r.vertices.size(), d.vertices.size());
  ASSERT_EQ(r.triangles.size(), d.triangles.size());
  for (size_t v = 0; v < d.vertices.size(); ++v)
    for (int b = 0; b < kBins; ++b) EXPECT_FLOAT_EQ(r.front[v][static_cast<size_t>(b)], d.front[v][static_cast<size_t>(b)]);
  // Inside the furnace every vertex sends L = L_e/(1 − ρ) = 2 (form-factor error: 1e-3 at most).
  for (const BinSpectrum& f : d.front) EXPECT_NEAR(f[12], 2.0f, 2e-3f);
  // The raster hook draws these radiances: the furnace is uniform (a flat spectrum of 2 at every
  // vertex), so every pixel has the same colour, within the vertices' 1e-3 spread.
  const RenderOptions ro = RenderOptions::fromScene(scene.render);
  const RadiosityFrame frame = renderRadiosityFrame(scene, ro, &r);
  EXPECT_FALSE(frame.solved);
  const ImageBuffer xyz = frame.frame.film.xyzImage();
  double mean = 0.0;
  for (int y = 0; y < xyz.height; ++y)
    for (int x = 0; x < xyz.width; ++x) mean += xyz.at(x, y, 1);
  mean /= xyz.width * xyz.height;
  EXPECT_GT(mean, 0.0);
  for (int y = 0; y < xyz.height; ++y)
    for (int x = 0; x < xyz.width; ++x) EXPECT_NEAR(xyz.at(x, y, 1) / mean, 1.0, 2e-3) << x << ", " << y;
  fs::remove_all(dir);
}

TEST(RadiositySolutionFile, BadFilesAreRefusedWithTheirPlace) {
  const fs::path dir = tempDir();
  const std::string p = writeText(dir / "bad.json", R"({"format": "spectral-radiosity-solution", "version": 2})").string();
  try {
    (void)readSolution(p);
    FAIL() << "accepted version 2";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/version"), std::string::npos) << e.what();
  }
  const std::string q = writeText(dir / "neg.json", R"({"format": "spectral-radiosity-solution", "version": 1, "bins_nm": [1]})").string();
  try {
    (void)readSolution(q);
    FAIL() << "accepted one bin edge";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/bins_nm"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(RadiositySolutionFile, ReflectanceAboveOneIsASceneError) {
  const fs::path dir = tempDir();
  std::string text = kFurnace;
  text.replace(text.find("\"kd\": 0.5"), 9, "\"kd\": 1.5");
  const Scene scene = loadScene(writeText(dir / "bright.json", text).string());
  try {
    (void)buildElements(scene, scene.render.radiosity);
    FAIL() << "accepted k_d = 1.5";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.jsonPath(), "/materials/wall/kd");
    EXPECT_NE(std::string(e.what()).find("'wall'"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace spectral::radiosity
