// A radiosity scene through `compare`: beside the comparison against POV-Ray's radiosity, a page
// and an index row against our own path tracer (compare.path_reference), and the render times of
// both sides measured alike (ours from scene load to film, POV-Ray's own parse + trace times).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "compare/lib/scene_compare.h"
#include "compare/lib/process.h"

namespace {

namespace fs = std::filesystem;
using namespace spectral::compare;

const fs::path kDir = fs::path(SPECTRAL_BINARY_DIR) / "test-radiosity-compare" / std::to_string(::getpid());

// An open unit box (floor, ceiling, back, red left, green right wall), lit by an emitting panel
// under the ceiling: the small Cornell box of the lecture, 16 × 16 pixels.
const char* kBox = R"({
 "camera": {"position": [0.5, 0.5, -1.4], "look_at": [0.5, 0.5, 0.5], "fov": 40, "resolution": [16, 16]},
 "materials": {
  "white": {"model": "lambert", "kd": 0.7},
  "red": {"model": "lambert", "kd": {"samples": [[400, 0.05], [550, 0.05], [600, 0.6], [700, 0.6]]}},
  "green": {"model": "lambert", "kd": {"samples": [[400, 0.1], [480, 0.5], [580, 0.5], [700, 0.1]]}},
  "lamp": {"model": "lambert", "kd": 0.0, "emission": 8}},
 "objects": [
  {"type": "quad", "corner": [0, 0, 0], "edge1": [0, 0, 1], "edge2": [1, 0, 0], "material": "white"},
  {"type": "quad", "corner": [0, 1, 0], "edge1": [1, 0, 0], "edge2": [0, 0, 1], "material": "white"},
  {"type": "quad", "corner": [0, 0, 1], "edge1": [1, 0, 0], "edge2": [0, 1, 0], "material": "white"},
  {"type": "quad", "corner": [0, 0, 0], "edge1": [0, 1, 0], "edge2": [0, 0, 1], "material": "red"},
  {"type": "quad", "corner": [1, 0, 0], "edge1": [0, 0, 1], "edge2": [0, 1, 0], "material": "green"},
  {"type": "quad", "corner": [0.35, 0.99, 0.35], "edge1": [0.3, 0, 0], "edge2": [0, 0, 0.3], "material": "lamp"}],
 "render": {"algorithm": "radiosity", "spp": 16, "radiosity": {"max_edge": 0.25, "threshold": 1e-3}},
 "compare": {"max_mean_delta_e": 100, "path_reference": {"spp": 256, "block": 4, "max_mean_delta_e": 100}}
})";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(RadiosityCompare, SecondComparisonAgainstThePathTracer) {
  if (findOnPath("povray").empty()) GTEST_SKIP() << "POV-Ray is not installed";
  fs::create_directories(kDir);
  const fs::path scene = kDir / "box.json";
  std::ofstream(scene) << kBox;
  SceneCompareOptions opt;
  opt.outDir = kDir / "report";
  opt.quiet = true;
  opt.threads = 2;
  const SceneCompareResult r = compareScene(scene, opt);

  ASSERT_TRUE(r.pathReport.has_value());
  const IndexRow& row = r.pathReport->row;
  EXPECT_EQ(row.name, "box · path tracer");
  EXPECT_EQ(row.reference, "path tracer");
  EXPECT_EQ(row.href, "box.path.html");
  EXPECT_EQ(r.report.row.reference, "POV-Ray");
  for (const char* f : {"box.html", "box.json", "box.path.html", "box.path.json", "box.files/path_reference.exr"})
    EXPECT_TRUE(fs::exists(opt.outDir / f)) << f;
  // Each page points at the other.
  EXPECT_NE(slurp(opt.outDir / "box.html").find("box.path.html"), std::string::npos);
  EXPECT_NE(slurp(opt.outDir / "box.path.html").find("box.html"), std::string::npos);
  // The path-traced page states the reference's standard error.
  EXPECT_NE(slurp(opt.outDir / "box.path.html").find("standard error"), std::string::npos);

  // The two solutions of the same light transport agree: 16 × 16 pixels compared in 4 × 4
  // blocks, the path tracer at 256 spp, radiosity on 1/4-unit elements (168) whose Gouraud
  // display smooths the shadow edges and corners. Measured 2026-12-21: mean ΔE00 1.27, p99 2.87.
  // The bound, 2.0, leaves room for another platform's rounding of the solve; a solution that
  // lost the interreflection (max_iterations 1: the lamp's direct light alone) measures 22.6.
  EXPECT_TRUE(std::isfinite(row.meanDeltaE));
  EXPECT_LT(row.meanDeltaE, 2.0) << "radiosity against the path tracer";
  EXPECT_GT(r.secondsPathReference, 0.0);

  // Times: ours from the load to the film, POV-Ray's from its own statistics — which leave out its
  // start-up, so they are at most its whole process.
  EXPECT_GT(r.secondsOurs, 0.0);
  EXPECT_GT(r.secondsPov, 0.0);
  const std::string pov = slurp(opt.outDir / "box.html");
  EXPECT_NE(pov.find("whole process"), std::string::npos);
  EXPECT_NE(pov.find("statistics)"), std::string::npos) << "POV-Ray's own times are on the page";
  if (::testing::UnitTest::GetInstance()->current_test_info()->result()->Passed()) fs::remove_all(kDir);
}

}  // namespace
