// `compare bench`: one scene's run time against error. Our renderer swept over samples per pixel
// (at each of the given wavelength counts) and, for the global models, the ray tree's depth;
// POV-Ray over its antialiasing (method 1 grids and method 2 adaptive thresholds), its
// max_trace_level, its dispersion_samples (dispersive scenes) and its radiosity count and
// error_bound (path and radiosity scenes); radiosity scenes over the element count, beside our
// path tracer, against its converged render (compare's path reference); every point run as a whole process `repeats` times, the medians
// of its process and render-alone times kept; its error (mean and p99 ΔE00, relMSE) against a
// converged render of its own (ours: deterministic evenly spaced wavelengths at high spp;
// POV-Ray: method 1 at 9×9 jittered) and, for POV-Ray, also against ours, so that its noise and
// its model difference are seen apart. Converged renders are cached in DIR/cache, keyed by a hash
// of the scene text, the settings and the program (its path, size and modification time).
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bench_curve.h"

namespace spectral::compare {

// One point of POV-Ray's radiosity sweep (its other settings: pov_physical.cpp's converged ones).
struct PovRadiositySetting {
  int count = 200;
  double errorBound = 0.5;
};

// POV-Ray's bands in its converged render of a dispersive scene.
inline constexpr int kConvergedDispersionSamples = 64;

struct BenchOptions {
  std::filesystem::path outDir;
  std::vector<int> spp{1, 4, 16, 64, 256};  // our sweep
  std::vector<int> wavelengths;             // one series per count; empty: the scene's
  std::vector<int> povGrid{1, 2, 4, 8};     // POV-Ray method 1, R×R samples (1: no antialiasing)
  std::vector<double> povAdaptive{0.3, 0.1, 0.03};  // POV-Ray method 2 thresholds, at depth 3
  // The global models (Whitted, Hall): ray-tree depths below the scene's max_depth, ours at
  // depthSpp, POV-Ray (max_trace_level = depth + 1) at a 4×4 jittered grid.
  std::vector<int> depths{1, 2, 3};
  int depthSpp = 16;
  std::vector<int> povDispersion{2, 4, 8, 16};  // dispersive scenes: POV-Ray's bands, at a 4×4 grid
  std::vector<PovRadiositySetting> povRadiosity{{50, 1.8}, {100, 1.0}, {200, 0.5}};  // path, radiosity scenes, at a 4×4 grid
  // Radiosity scenes: our element counts (the scene's solver and display; each point solves),
  // beside our path tracer at each spp; both against our path-traced converged render.
  std::vector<int> elements{800, 3200, 12800};
  int referenceSpp = 1024, referenceWavelengths = 16;
  int repeats = 3;
  int threads = 1;                              // both renderers' threads in the sweep
  std::optional<std::pair<int, int>> resolution;  // both renderers; unset: the scene's
  std::string povray = "povray";
  std::string spectral;  // our program; empty: the spectral next to the running program, else PATH
  double timeoutSeconds = 600;
  bool skipsSeries = true;  // our first wavelength count again with every skip off (spectral render --no-skips)
  bool quiet = false;
};

struct SceneBenchResult {
  std::string name;                // the scene's stem
  std::string href;                // its page, relative to outDir
  std::vector<BenchPoint> points;  // ours, then POV-Ray's
  std::vector<std::string> notes;  // what was not run and why, the machine's load
  std::vector<std::string> skips;  // what the renderer skips in this scene (spectral info's lines)
  double loadBefore = -1, loadAfter = -1;  // 1-minute load average around the scene's runs
};

// The renderer name of our series with every skip off (not one of the reach table's renderers).
inline constexpr const char* kOursNoSkips = "ours, skips off";

// The error thresholds of the reach table (mean ΔE00).
inline const std::vector<double> kBenchThresholds{1.0, 0.5, 0.25};

// Runs the sweep and writes DIR/<stem>.bench.html, DIR/<stem>.bench.csv and the images under
// DIR/<stem>.bench/. Throws std::runtime_error naming the scene (a failed run, a bad scene).
SceneBenchResult benchScene(const std::filesystem::path& scene, const BenchOptions& options);

}  // namespace spectral::compare
