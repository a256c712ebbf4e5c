// `compare bench`: a small sweep of ours and POV-Ray's on a 32 × 24 Phong scene, end to end —
// the CSV's points, our error falling with the samples, the page's two plots and reach table, the
// index, the converged renders cached; the depth and dispersion sweeps on a Whitted glass scene;
// a radiosity scene's elements beside the path tracer; and its errors (a missing POV-Ray, a
// missing file, a folder with a bad scene, a bad --pov-radiosity point) named, with a non-zero exit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/run_program.h"

namespace {

namespace fs = std::filesystem;

const fs::path kDir = fs::path(SPECTRAL_BINARY_DIR) / "test-compare-bench" / std::to_string(::getpid());
const std::string kCompare = std::string(SPECTRAL_BINARY_DIR) + "/bin/compare";

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

const char* kScene = R"({"description": "a Phong sphere on a plane, lifted RGB spheres",
 "camera": {"position": [0, 1.2, -5], "look_at": [0, 0.8, 0], "fov": 40, "resolution": [32, 24]},
 "materials": {"shiny": {"model": "phong", "ka": 0.2, "kd": {"rgb": [0.8, 0.3, 0.2]}, "ks": 0.5, "m": 30},
               "floor": {"model": "lambert", "ka": 0.2, "kd": 0.5}},
 "lights": [{"type": "ambient", "Ea": 0.1}, {"type": "point", "position": [2, 4, -3], "I": 0.8}],
 "objects": [{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "shiny"},
             {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"}],
 "render": {"wavelengths": 8, "spp": 16, "seed": 1}})";

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::string cur;
    bool quoted = false;
    for (size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (c == '"') {
        if (quoted && i + 1 < line.size() && line[i + 1] == '"') cur += '"', ++i;
        else quoted = !quoted;
      } else if (c == ',' && !quoted) {
        f.push_back(cur), cur.clear();
      } else {
        cur += c;
      }
    }
    f.push_back(cur);
    rows.push_back(f);
  }
  return rows;
}

const std::string kSweep = " --spp 1 4 16 --pov-grid 1 2 --pov-adaptive 0.3 --repeats 1 --reference-spp 256 -q";

TEST(CompareBench, SweepsBothRenderersAndWritesPageCsvAndIndex) {
  const fs::path scene = kDir / "lifted.json", out = kDir / "out";
  write(scene, kScene);
  const auto r = spectral::test::runProgram("'" + kCompare + "' bench '" + scene.string() + "' -o '" + out.string() + "'" + kSweep);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto rows = csvRows(read(out / "lifted.bench.csv"));
  // header, ours at 1/4/16 spp, the same with every skip off, POV-Ray -A, +R2, +AM2 0.3
  ASSERT_EQ(rows.size(), 1u + 3u + 3u + 3u);
  ASSERT_EQ(rows[0].size(), 13u);
  for (size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 13u);
    EXPECT_EQ(rows[i][0], i <= 3 ? "ours" : i <= 6 ? "ours, skips off" : "POV-Ray");
    EXPECT_GT(std::stod(rows[i][4]), 0.0);                    // process time
    // Render alone: POV-Ray prints its times in milliseconds, and a 32 × 24 frame at one sample
    // can take 0.000 of them; ours is timed in the process.
    if (rows[i][0] == "POV-Ray") EXPECT_GE(std::stod(rows[i][5]), 0.0);
    else EXPECT_GT(std::stod(rows[i][5]), 0.0);
    EXPECT_LE(std::stod(rows[i][5]), std::stod(rows[i][4]));  // … inside the process
    EXPECT_GE(std::stod(rows[i][7]), 0.0);                    // mean ΔE00 against its own converged render
  }
  // Our error falls with the samples (stratified jitter and wavelengths: from 1 to 16 spp by far
  // more than the seed's luck could undo).
  const double e1 = std::stod(rows[1][7]), e4 = std::stod(rows[2][7]), e16 = std::stod(rows[3][7]);
  EXPECT_GT(e1, 1.5 * e4);
  EXPECT_GT(e4, 1.5 * e16);
  // With every skip off the grey floor loses its exact colour (the per-surface wavelength
  // reduction): at 16 spp its colour noise shows in the error. (Since a pixel's N·S wavelengths
  // are stratified together (heroDraw, pixel_strata.h) that noise is smaller: the ratio, 2.6
  // before, was 1.34 when it was made.)
  EXPECT_GT(std::stod(rows[6][7]), 1.2 * e16);
  // POV-Ray's error against ours includes the model difference and its own noise: not below its noise alone by much.
  EXPECT_GT(std::stod(rows[7][10]), 0.5 * std::stod(rows[7][7]));

  const std::string page = read(out / "lifted.bench.html");
  size_t svgs = 0;
  for (size_t at = page.find("<svg"); at != std::string::npos; at = page.find("<svg", at + 1)) ++svgs;
  EXPECT_EQ(svgs, 2u);
  EXPECT_NE(page.find("lifted.bench.csv"), std::string::npos);
  EXPECT_NE(page.find("Time to reach a mean ΔE00"), std::string::npos);
  EXPECT_NE(page.find("+AM2 +A0.3 +R3"), std::string::npos);
  EXPECT_NE(page.find("What the skips buy"), std::string::npos);
  EXPECT_NE(page.find("where a camera ray meets floor"), std::string::npos);  // spectral info's line
  EXPECT_EQ(page.find("http://"), page.find("http://www.w3.org/2000/svg"));  // nothing fetched: only the SVG namespace
  const std::string index = read(out / "index.html");
  EXPECT_NE(index.find("href=\"lifted.bench.html\""), std::string::npos);
  EXPECT_NE(index.find("Geometric means"), std::string::npos);
  // Both converged renders are cached; a second run reads them.
  size_t cached = 0;
  for (const auto& e : fs::directory_iterator(out / "cache")) cached += e.path().extension() == ".exr";
  EXPECT_EQ(cached, 2u);
  const auto again = spectral::test::runProgram("'" + kCompare + "' bench '" + scene.string() + "' -o '" + out.string() + "'" + kSweep);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(read(out / "lifted.bench.html").find("converged render: cached"), std::string::npos);
}

// The sweeps beyond the samples: a Whitted scene with a mirror and a dispersive glass sphere,
// max_depth 3. Ours and POV-Ray's ray trees cut at depth 0 and 1 (max_trace_level 1 and 2), and
// POV-Ray's dispersion bands at 2 and 8.
const char* kGlassScene = R"({"description": "a mirror and a dispersive glass sphere over a checker floor",
 "camera": {"position": [0, 1.2, -5], "look_at": [0, 0.8, 0], "fov": 40, "resolution": [32, 24]},
 "materials": {"mirror": {"model": "phong", "ka": 0.05, "kd": 0.1, "ks": 0.7, "m": 60},
               "glass": {"model": "phong", "ka": 0, "kd": 0, "ks": 0.1, "m": 120, "kt": 0.9, "ior": "N-SF11"},
               "floor": {"model": "lambert", "ka": 0.3, "kd": {"checker": [0.8, 0.15], "scale": 1}}},
 "lights": [{"type": "ambient", "Ea": 0.1}, {"type": "point", "position": [2, 4, -3], "I": 0.8}],
 "objects": [{"type": "sphere", "center": [-1.1, 1, 0], "radius": 1, "material": "mirror"},
             {"type": "sphere", "center": [1.1, 1, -0.5], "radius": 0.9, "material": "glass"},
             {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"}],
 "render": {"algorithm": "whitted", "max_depth": 3, "wavelengths": 8, "spp": 16, "seed": 1}})";

TEST(CompareBench, SweepsTheRayTreeDepthAndPovRaysDispersionBands) {
  const fs::path scene = kDir / "glass.json", out = kDir / "glass-out";
  write(scene, kGlassScene);
  const auto r = spectral::test::runProgram("'" + kCompare + "' bench '" + scene.string() + "' -o '" + out.string() +
                                            "' --spp 16 --pov-grid 4 --pov-adaptive 0.3 --repeats 1 --reference-spp 128 "
                                            "--no-skip-series --depths 0 1 5 --depth-spp 16 --pov-dispersion 2 8 -q");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto rows = csvRows(read(out / "glass.bench.csv"));
  // header; ours 16 spp, max_depth 0 and 1 (5 is not below the scene's 3: not run); POV-Ray +R4,
  // +AM2 0.3, max_trace_level 1 and 2, dispersion_samples 2 and 8
  ASSERT_EQ(rows.size(), 1u + 3u + 6u) << read(out / "glass.bench.csv");
  auto row = [&](const std::string& setting) -> const std::vector<std::string>& {
    for (const auto& x : rows)
      if (x.size() > 2 && x[2] == setting) return x;
    ADD_FAILURE() << "no point '" << setting << "'";
    return rows[0];
  };
  const double full = std::stod(row("16 spp, N = 8")[7]), d0 = std::stod(row("max_depth 0, 16 spp")[7]),
               d1 = std::stod(row("max_depth 1, 16 spp")[7]);
  // Each level cut takes light out of the mirror and the glass: far more error than the noise.
  EXPECT_GT(d0, 1.5 * d1);
  EXPECT_GT(d1, 2.0 * full);
  EXPECT_EQ(row("max_depth 1, 16 spp")[1], "ours, max_depth (16 spp)");
  // POV-Ray's tree cut at the same place loses the same light: its error against its own
  // converged render is our truncation error to within what separates the two renderers and the
  // noise (a third, against a cut that costs ΔE00 several times the noise).
  const double p0 = std::stod(row("max_trace_level 1, 16 spp")[7]), p1 = std::stod(row("max_trace_level 2, 16 spp")[7]);
  EXPECT_NEAR(p0, d0, d0 / 3.0);
  EXPECT_NEAR(p1, d1, d1 / 3.0);
  // Two bands split the glass's light into two colours: more error than eight.
  EXPECT_GT(std::stod(row("dispersion_samples 2, 16 spp")[7]), std::stod(row("dispersion_samples 8, 16 spp")[7]));
  EXPECT_EQ(row("dispersion_samples 8, 16 spp")[1], "POV-Ray dispersion_samples (16 spp)");
  const std::string page = read(out / "glass.bench.html");
  EXPECT_NE(page.find("POV-Ray max_trace_level (16 spp)"), std::string::npos);
  EXPECT_NE(page.find("dispersion_samples 64"), std::string::npos);  // its converged render's bands
}

// A dispersive index on a surface that only reflects (Hall's Fresnel term reads it): POV-Ray
// refracts nothing there, so its dispersion bands change nothing and are not swept, and its
// converged render takes no bands.
TEST(CompareBench, ReflectingDispersiveSurfaceGetsNoDispersionSweep) {
  const fs::path scene = kDir / "reflecting.json", out = kDir / "reflecting-out";
  write(scene, R"({"camera": {"position": [0, 1.2, -5], "look_at": [0, 0.8, 0], "fov": 40, "resolution": [32, 24]},
   "materials": {"coated": {"model": "phong", "ka": 0.05, "kd": 0.3, "ks": 0.5, "m": 60, "ior": "N-SF11"},
                 "floor": {"model": "lambert", "ka": 0.3, "kd": 0.5}},
   "lights": [{"type": "ambient", "Ea": 0.1}, {"type": "point", "position": [2, 4, -3], "I": 0.8}],
   "objects": [{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "coated"},
               {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"}],
   "render": {"algorithm": "hall", "max_depth": 2, "wavelengths": 8, "spp": 4, "seed": 1}})");
  const auto r = spectral::test::runProgram("'" + kCompare + "' bench '" + scene.string() + "' -o '" + out.string() +
                                            "' --spp 4 --pov-grid 2 --pov-adaptive 0.3 --repeats 1 --reference-spp 32 "
                                            "--no-skip-series --depths 5 --pov-dispersion 2 8 -q");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const std::string csv = read(out / "reflecting.bench.csv");
  EXPECT_EQ(csv.find("dispersion_samples"), std::string::npos) << csv;
  EXPECT_EQ(csvRows(csv).size(), 1u + 1u + 2u) << csv;  // header, ours 4 spp, POV-Ray +R2 and +AM2 0.3
  EXPECT_EQ(read(out / "reflecting.bench.html").find("dispersion_samples 64"), std::string::npos);
}

// --references-only fills the cache and times nothing; the sweep after it reads both renders.
TEST(CompareBench, ReferencesOnlyCachesTheConvergedRendersForTheSweep) {
  const fs::path scene = kDir / "refonly.json", out = kDir / "refonly-out";
  write(scene, R"({"camera": {"position": [0, 1, -5], "look_at": [0, 1, 0], "fov": 40, "resolution": [24, 18]},
   "materials": {"grey": {"model": "lambert", "ka": 0.2, "kd": 0.6}},
   "lights": [{"type": "ambient", "Ea": 0.1}, {"type": "point", "position": [2, 4, -3], "I": 0.8}],
   "objects": [{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "grey"},
               {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "grey"}],
   "render": {"algorithm": "local", "wavelengths": 8, "spp": 4, "seed": 1}})");
  const std::string common = " --reference-spp 16 --repeats 1 --no-skip-series -q";
  const auto first = spectral::test::runProgram("'" + kCompare + "' bench '" + scene.string() + "' -o '" + out.string() +
                                                "' --references-only" + common);
  ASSERT_EQ(first.status, 0) << first.out << first.err;
  size_t cached = 0;
  for (const auto& e : fs::directory_iterator(out / "cache")) cached += e.path().extension() == ".exr";
  EXPECT_EQ(cached, 2u);  // ours and POV-Ray's
  EXPECT_EQ(csvRows(read(out / "refonly.bench.csv")).size(), 1u);  // the header: no point was timed
  const auto sweep = spectral::test::runProgram("'" + kCompare + "' bench '" + scene.string() + "' -o '" + out.string() +
                                                "' --spp 2 --pov-grid 1 --pov-adaptive 0.3" + common);
  ASSERT_EQ(sweep.status, 0) << sweep.out << sweep.err;
  EXPECT_EQ(csvRows(read(out / "refonly.bench.csv")).size(), 1u + 1u + 2u);
  const std::string page = read(out / "refonly.bench.html");
  size_t hits = 0;
  for (size_t at = page.find("converged render: cached"); at != std::string::npos; at = page.find("converged render: cached", at + 1))
    ++hits;
  EXPECT_EQ(hits, 2u) << "both converged renders read from the cache";
}

// A radiosity scene: our element counts and our path tracer's spp, both against the path
// tracer's converged render (POV-Ray is not run: the scene's reference is our ray tracer).
TEST(CompareBench, SweepsRadiosityElementsBesideThePathTracer) {
  const fs::path scene = kDir / "rad.json", out = kDir / "rad-out";
  write(scene, R"({"camera": {"position": [0.5, 0.5, -1.5], "look_at": [0.5, 0.3, 0.5], "fov": 50, "resolution": [32, 24]},
   "materials": {"lamp": {"model": "lambert", "kd": 0.5, "emission": 1},
                 "floor": {"model": "lambert", "kd": {"rgb": [0.7, 0.5, 0.3]}}},
   "objects": [{"type": "quad", "corner": [0.3, 1, 0.3], "edge1": [0.4, 0, 0], "edge2": [0, 0, 0.4], "material": "lamp"},
               {"type": "quad", "corner": [0, 0, 0], "edge1": [0, 0, 1], "edge2": [1, 0, 0], "material": "floor"}],
   "render": {"algorithm": "radiosity", "spp": 16, "radiosity": {"ambient": false}},
   "compare": {"reference": "raytracer"}})");
  const auto r = spectral::test::runProgram("'" + kCompare + "' bench '" + scene.string() + "' -o '" + out.string() +
                                            "' --elements 4 1024 --spp 4 16 --reference-spp 256 --repeats 1 -q");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto rows = csvRows(read(out / "rad.bench.csv"));
  ASSERT_EQ(rows.size(), 1u + 4u) << read(out / "rad.bench.csv");
  EXPECT_EQ(rows[1][1], "ours, radiosity (progressive solver)");
  EXPECT_EQ(rows[1][2], "4 elements");
  EXPECT_EQ(rows[3][1], "ours, path traced, N = 16");
  // Finer elements follow the floor's fall-off better (measured 0.163 → 0.110 mean ΔE00); the
  // path tracer's noise falls as 1/√spp (0.199 → 0.062).
  EXPECT_LT(std::stod(rows[2][7]), 0.8 * std::stod(rows[1][7]));
  EXPECT_LT(std::stod(rows[4][7]), 0.5 * std::stod(rows[3][7]));
  EXPECT_NE(read(out / "rad.bench.html").find("POV-Ray not run"), std::string::npos);
}

TEST(CompareBench, ErrorsNameTheSceneAndExitNonZero) {
  const fs::path rad = kDir / "errors" / "rad.json", out = kDir / "errors-out";
  write(rad, R"({"camera": {"resolution": [8, 8]},
   "materials": {"w": {"model": "lambert", "kd": 0.5, "emission": 1}},
   "objects": [{"type": "quad", "corner": [0, 0, 1], "edge1": [1, 0, 0], "edge2": [0, 1, 0], "material": "w"}],
   "render": {"algorithm": "radiosity"}})");
  // A POV-Ray that is not there: named before anything is rendered, nothing written.
  const auto one = spectral::test::runProgram("'" + kCompare + "' bench '" + rad.string() + "' -o '" + out.string() + "'" + kSweep +
                                              " --povray /nonexistent/povray");
  EXPECT_EQ(one.status, 1);
  EXPECT_NE(one.err.find("/nonexistent/povray"), std::string::npos) << one.err;
  EXPECT_FALSE(fs::exists(out / "rad.bench.html"));
  EXPECT_FALSE(fs::exists(out / "cache"));

  const auto missing = spectral::test::runProgram("'" + kCompare + "' bench '" + (kDir / "nope.json").string() + "' -o '" + out.string() + "'");
  EXPECT_EQ(missing.status, 2);  // usage: CLI11's existing-path check
  EXPECT_NE(missing.err.find("nope.json"), std::string::npos);
  const auto badRadiosity =
      spectral::test::runProgram("'" + kCompare + "' bench '" + rad.string() + "' -o '" + out.string() + "' --pov-radiosity 100:1 50");
  EXPECT_EQ(badRadiosity.status, 2);
  EXPECT_NE(badRadiosity.err.find("'50': expected COUNT:ERROR_BOUND"), std::string::npos) << badRadiosity.err;

  // A folder: the bad scene's row says why, the others are benched, the exit is 1.
  write(kDir / "folder" / "broken.json", "{\"camera\": ");
  std::string good = kScene;
  good.replace(good.rfind('}'), 1, R"(, "compare": {"reference": "raytracer"}})");  // ours alone: quick
  write(kDir / "folder" / "good.json", good);
  const auto folder = spectral::test::runProgram("'" + kCompare + "' bench '" + (kDir / "folder").string() + "' -o '" + out.string() + "'" + kSweep);
  EXPECT_EQ(folder.status, 1);
  const std::string index = read(out / "index.html");
  EXPECT_NE(index.find("broken"), std::string::npos);
  EXPECT_NE(index.find("broken.json"), std::string::npos);  // the error names the file
  EXPECT_NE(index.find("href=\"good.bench.html\""), std::string::npos);
}

}  // namespace

class BenchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    if (::testing::UnitTest::GetInstance()->failed_test_count() == 0) fs::remove_all(kDir);
  }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new BenchCleanup);
