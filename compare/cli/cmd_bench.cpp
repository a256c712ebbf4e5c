// `compare bench SCENE|DIR -o DIR`: run time against error, ours and POV-Ray's, per scene
// (compare/lib/scene_bench.h), DIR/index.html with the time ratios' geometric means.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <memory>

#include "compare/lib/bench_page.h"
#include "compare/lib/scene_bench.h"
#include "compare/lib/scene_folder.h"
#include "compare/lib/text_files.h"
#include "spectral/scene/scene_loader.h"

namespace spectral::compare::cli {

extern int gExitCode;
namespace fs = std::filesystem;

namespace {

struct BenchArgs {
  std::string input, out = "reports/bench";
  BenchOptions opt;
  std::vector<int> resolution;
  std::vector<std::string> povRadiosity;  // COUNT:ERROR_BOUND
  const CLI::Option* povRadiosityOption = nullptr;  // given: its points replace the default ones
  bool samplesOnly = false;  // no depth, dispersion_samples or radiosity sweeps
  bool referencesOnly = false;  // the converged renders alone, cached for a later timed run
};

// "COUNT:ERROR_BOUND" of --pov-radiosity; throws CLI::ValidationError naming what is wrong.
PovRadiositySetting parseRadiositySetting(const std::string& s) {
  const auto colon = s.find(':');
  try {
    if (colon == std::string::npos) throw std::invalid_argument("no colon");
    size_t used = 0;
    PovRadiositySetting r;
    r.count = std::stoi(s.substr(0, colon), &used);
    if (used != colon) throw std::invalid_argument("count");
    const std::string bound = s.substr(colon + 1);
    r.errorBound = std::stod(bound, &used);
    if (used != bound.size()) throw std::invalid_argument("bound");
    if (r.count < 1 || r.count > 1600 || !(r.errorBound > 0.0 && r.errorBound <= 10.0)) throw std::invalid_argument("range");
    return r;
  } catch (const std::logic_error&) {
    throw CLI::ValidationError(fmt::format("'{}': expected COUNT:ERROR_BOUND, COUNT 1 to 1600 (POV-Ray's limit), ERROR_BOUND in (0, 10]", s));
  }
}

int runBench(BenchArgs& a) {
  const std::vector<fs::path> scenes = fs::is_directory(a.input) ? sceneFilesIn(a.input) : std::vector<fs::path>{a.input};
  if (!a.resolution.empty()) a.opt.resolution = std::make_pair(a.resolution[0], a.resolution[1]);
  a.opt.outDir = a.out;
  if (a.povRadiosityOption && a.povRadiosityOption->count() > 0) {
    a.opt.povRadiosity.clear();
    for (const std::string& r : a.povRadiosity) a.opt.povRadiosity.push_back(parseRadiositySetting(r));
  }
  if (a.samplesOnly || a.referencesOnly) {
    a.opt.depths.clear();
    a.opt.povDispersion.clear();
    a.opt.povRadiosity.clear();
  }
  if (a.referencesOnly) {
    a.opt.spp.clear();
    a.opt.povGrid.clear();
    a.opt.povAdaptive.clear();
    a.opt.elements.clear();
    a.opt.skipsSeries = false;
  }
  fs::create_directories(a.out);
  std::vector<SceneBenchResult> done;
  std::vector<std::pair<std::string, std::string>> failed;
  const bool single = scenes.size() == 1;
  const std::vector<std::string> header{
      fmt::format("ours: {} spp; POV-Ray: method 1 grids {} and method 2 thresholds {} at depth 3; {} run(s) a point, "
                  "the median; {} thread(s)",
                  fmt::join(a.opt.spp, ", "), fmt::join(a.opt.povGrid, ", "), fmt::join(a.opt.povAdaptive, ", "), a.opt.repeats,
                  a.opt.threads)};
  for (const auto& s : scenes) {
    if (!a.opt.quiet) std::printf("%s\n", s.stem().string().c_str());
    try {
      done.push_back(benchScene(s, a.opt));
    } catch (const std::exception& e) {
      if (single) throw;  // one scene: its error is the command's
      failed.emplace_back(s.stem().string(), e.what());
      if (!a.opt.quiet) std::printf("  error: %s\n", e.what());
    }
    std::fflush(stdout);
    // Kept current as the scenes finish, so that a long bench can be read (or stopped) part way.
    const int finished = static_cast<int>(done.size() + failed.size()), total = static_cast<int>(scenes.size());
    std::vector<std::string> settings = header;
    if (finished < total) settings.push_back(fmt::format("partial: {} of {} scenes finished", finished, total));
    writeFileAtomically(fs::path(a.out) / "index.html", benchIndexHtml(done, failed, settings));
  }
  if (!a.opt.quiet) {
    for (const auto& r : done)
      for (double t : kBenchThresholds)
        std::printf("%-26s mean ΔE00 ≤ %-4g POV-Ray / ours: whole process %s, render alone %s\n", r.name.c_str(), t,
                    fmt::format("{:.3g}", reachRatio(r.points, t, BenchClock::Process)).c_str(),
                    fmt::format("{:.3g}", reachRatio(r.points, t, BenchClock::Render)).c_str());
    std::printf("report: %s\n", (fs::path(a.out) / "index.html").string().c_str());
  }
  return failed.empty() ? 0 : 1;
}

}  // namespace

void addBenchCommand(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand("bench", "Run time against error: sweep our settings and POV-Ray's on SCENE (or every scene of a folder), "
                                          "write the curves, the CSV and the time each needs to reach mean ΔE00 ≤ 1, 0.5, 0.25");
  cmd->add_option("input", a->input, "scene file (JSON) or folder of scene files")->required()->check(CLI::ExistingPath);
  cmd->add_option("-o,--out", a->out, "report folder (converged renders cached in DIR/cache)")->capture_default_str();
  cmd->add_option("--spp", a->opt.spp, "our samples per pixel, one point each")->check(CLI::Range(1, kMaxSpp))->capture_default_str();
  cmd->add_option("--wavelengths", a->opt.wavelengths, "one of our series per count (4, 8, 16; default: the scene's)")
      ->check(CLI::IsMember({4, 8, 16}));
  cmd->add_option("--pov-grid", a->opt.povGrid, "POV-Ray method 1 grid sides R (R×R samples; 1: no antialiasing)")
      ->check(CLI::Range(1, 9))
      ->capture_default_str();
  cmd->add_option("--pov-adaptive", a->opt.povAdaptive, "POV-Ray method 2 thresholds (depth 3)")
      ->check(CLI::Range(0.0, 3.0))
      ->capture_default_str();
  cmd->add_option("--depths", a->opt.depths, "Whitted and Hall scenes: ray-tree depths below the scene's max_depth, both renderers")
      ->check(CLI::Range(0, kMaxRenderDepth))
      ->capture_default_str();
  cmd->add_option("--depth-spp", a->opt.depthSpp, "our samples per pixel in the depth sweep (POV-Ray: a 4×4 grid)")
      ->check(CLI::Range(1, kMaxSpp))
      ->capture_default_str();
  cmd->add_option("--elements", a->opt.elements, "radiosity scenes: our element counts (each point solves; beside our path tracer at each --spp)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--pov-dispersion", a->opt.povDispersion, "dispersive scenes: POV-Ray's dispersion_samples, at a 4×4 grid")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  a->povRadiosityOption = cmd->add_option("--pov-radiosity", a->povRadiosity,
                  "path scenes: POV-Ray's radiosity COUNT:ERROR_BOUND points, at a 4×4 grid (default 50:1.8 100:1 200:0.5)")
      ->each([](const std::string& v) { parseRadiositySetting(v); });
  cmd->add_option("--reference-spp", a->opt.referenceSpp, "samples per pixel of our converged reference")
      ->check(CLI::Range(1, kMaxSpp))
      ->capture_default_str();
  cmd->add_option("--repeats", a->opt.repeats, "runs of every point (the median is kept)")->check(CLI::Range(1, 100))->capture_default_str();
  cmd->add_option("--threads", a->opt.threads, "threads of both renderers in the sweep (0: all)")
      ->check(CLI::Range(0, kMaxThreads))
      ->capture_default_str();
  cmd->add_option("--resolution", a->resolution, "W H: both renderers at this size instead of the scene's")
      ->expected(2)
      ->check(CLI::Range(1, kMaxImageSide));
  cmd->add_option("--povray", a->opt.povray, "the POV-Ray program")->capture_default_str();
  cmd->add_option("--spectral", a->opt.spectral, "our renderer (default: the spectral next to compare, else on PATH)");
  cmd->add_option("--timeout", a->opt.timeoutSeconds, "seconds one run may take")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_flag("--samples-only", a->samplesOnly,
                "sweep samples per pixel and antialiasing only (no depth, dispersion_samples or radiosity sweeps)");
  cmd->add_flag("--references-only", a->referencesOnly,
                "render and cache the converged renders only, no sweep (a later run on the same DIR reads them, so "
                "that its timed points run on an otherwise idle machine)");
  cmd->add_flag("!--no-skip-series", a->opt.skipsSeries, "no series with every skip off (what the skips save and cost)");
  cmd->add_flag("-q,--quiet", a->opt.quiet, "print nothing");
  cmd->footer("Exit status: 0 every scene benched, 1 error (a scene failed: its row says why), 2 usage.");
  cmd->callback([a] {
    try {
      gExitCode = runBench(*a);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "compare: error: %s\n", e.what());
      gExitCode = 1;
    }
  });
}

}  // namespace spectral::compare::cli
