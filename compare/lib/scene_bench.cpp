#include "scene_bench.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <stdexcept>

#include "bench_page.h"
#include "image_metrics.h"
#include "pov_materials.h"
#include "pov_physical.h"
#include "pov_times.h"
#include "pov_translate.h"
#include "process.h"
#include "text_files.h"
#include "spectral/core/input_file.h"
#include "spectral/render/scene_analysis.h"
#include "spectral/scene/scene_loader.h"

namespace spectral::compare {
namespace fs = std::filesystem;

namespace {

// FNV-1a, 64 bits: a stable key for the cache (not a security hash).
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

// A program's identity for the cache key: its path, size and modification time (a rebuilt
// renderer makes new converged renders).
std::string programStamp(const std::string& program) {
  std::error_code sizeError, timeError;
  const auto size = fs::file_size(program, sizeError);
  const auto time = fs::last_write_time(program, timeError).time_since_epoch().count();
  return fmt::format("{}@{}@{}", program, sizeError ? 0 : size, timeError ? 0 : static_cast<long long>(time));
}

double loadAverage() {
  std::ifstream in("/proc/loadavg");
  double l = -1;
  if (in) in >> l;
  return l;
}

// The "render time: T s" line `spectral render --print-time` prints; < 0 when it is missing.
double printedRenderTime(const std::string& output) {
  const auto at = output.rfind("render time: ");
  if (at == std::string::npos) return -1;
  return std::strtod(output.c_str() + at + 13, nullptr);
}

struct Run {
  double process = 0, render = 0;
};

// A program run `repeats` times in `work`; the medians of its times. `image` must be written.
Run runRepeated(const std::vector<std::string>& argv, const fs::path& work, const fs::path& image, int repeats, double timeout,
                const fs::path& scene, bool pov) {
  std::vector<double> process, render;
  const std::string who = pov ? "POV-Ray" : "spectral render";
  for (int k = 0; k < repeats; ++k) {
    std::error_code ec;
    fs::remove(image, ec);  // a stale image must not pass for this run's
    const ProcessResult pr = runProcess(argv, work.string(), timeout);
    checkRun(pr, scene, who, joinedArgv(argv), image, timeout);
    process.push_back(pr.seconds);
    if (pov) {
      const PovTimes t = parsePovTimes(pr.output);
      render.push_back(t.found ? t.renderSeconds() : pr.seconds);
    } else {
      const double t = printedRenderTime(pr.output);
      if (t < 0) throw std::runtime_error(fmt::format("{}: '{}' printed no render time", scene.string(), joinedArgv(argv)));
      render.push_back(t);
    }
  }
  return {median(process), median(render)};
}

// A point's names and times; its errors are the caller's.
BenchPoint timedPoint(const std::string& renderer, const std::string& series, const std::string& setting, double cost, const Run& run,
                      int repeats) {
  BenchPoint p;
  p.renderer = renderer;
  p.series = series;
  p.setting = setting;
  p.cost = cost;
  p.processSeconds = run.process;
  p.renderSeconds = run.render;
  p.repeats = repeats;
  return p;
}

BenchError errorOf(const RgbImage& test, const RgbImage& reference, const std::string& colorSpace) {
  CompareOptions o;
  o.colorSpace = colorSpace;
  const ImageComparison c = compareImages(test, reference, o);
  return {c.deltaE.mean, c.deltaE.p99, c.relMse};
}

// What both renderers are handed: the scene, its size, the threads.
struct Job {
  fs::path scene, work, cache;
  const BenchOptions* opt = nullptr;
  Scene loaded;
  std::string spectral, povray, sceneText;
};

std::vector<std::string> oursArgv(const Job& j, int spp, int wavelengths, const std::string& out, int threads, bool skips = true) {
  std::vector<std::string> argv{j.spectral, "render", fs::absolute(j.scene).string(), "-o", out, "--spp", std::to_string(spp),
                                "--wavelengths", std::to_string(wavelengths), "--threads", std::to_string(threads), "-q",
                                "--print-time"};
  if (!skips) argv.push_back("--no-skips");
  if (j.opt->resolution)
    argv.insert(argv.end(), {"--resolution", std::to_string(j.opt->resolution->first), std::to_string(j.opt->resolution->second)});
  return argv;
}

// The POV-Ray scene, written for the point about to run (its text is the same for every
// antialiasing setting; the command line carries the setting), and its argv: the sweep's threads,
// or all of them (`threads` 0, POV-Ray's default) for the converged render, which is not timed.
std::vector<std::string> povArgv(const Job& j, const PovTranslation& t, const std::string& image, int threads) {
  writeFileAtomically(j.work / "scene.pov", t.sdl);
  writePovImages(t, j.work);
  std::vector<std::string> argv{j.povray, "-D", "-V", "+FE", "+O" + image, "+Iscene.pov"};
  argv.insert(argv.end(), t.renderArgs.begin(), t.renderArgs.end());
  if (threads > 0) argv.push_back(fmt::format("+WT{}", threads));
  return argv;
}
std::vector<std::string> povArgv(const Job& j, const Scene& scene, const PovTranslateOptions& po, const std::string& image,
                                 int threads) {
  return povArgv(j, translateToPov(scene, po), image, threads);
}

// A converged render, cached under DIR/cache by the hash of everything that makes it.
RgbImage converged(const Job& j, const std::string& what, const std::vector<std::string>& argv, const fs::path& image,
                   const std::string& key, bool pov, std::vector<std::string>& notes) {
  const fs::path cached = j.cache / fmt::format("{}.{}.{:016x}.exr", j.scene.stem().string(), what, fnv1a(key));
  if (fs::exists(cached)) {
    notes.push_back(fmt::format("{} converged render: cached ({})", what, cached.filename().string()));
    return readRgbImage(cached.string());
  }
  fs::create_directories(j.cache);
  runRepeated(argv, j.work, image, 1, j.opt->timeoutSeconds * 20, j.scene, pov);
  RgbImage img = readRgbImage(image.string());
  fs::copy_file(image, cached.string() + ".tmp", fs::copy_options::overwrite_existing);
  fs::rename(cached.string() + ".tmp", cached);
  return img;
}

// A material with a wavelength-dependent index that some shape uses and the POV-Ray translation
// refracts through (dispersion bends nothing else there): the scenes that get a dispersion sweep.
bool sceneDisperses(const Scene& scene) {
  for (const Shape& sh : scene.shapes) {
    const Material& m = scene.materials[static_cast<size_t>(sh.material)];
    if (m.hasIor && m.ior.isDispersive() && povRefracts(m, scene.render.algorithm)) return true;
  }
  return false;
}

// POV-Ray's radiosity beyond its converged settings (pov_physical.cpp: these cost 22× the time
// of those and differ from them by mean ΔE00 0.26 on cornell_path), for the reference of the
// radiosity sweep.
PovRadiosity fineRadiosity(const Scene& scene) {
  PovRadiosity r = convergedPovRadiosity(scene);
  r.count = 1000;
  r.errorBound = 0.3;
  r.pretraceEnd = 0.004;
  r.nearestCount = 10;
  r.minimumReuse = 0.005;
  return r;
}

}  // namespace

SceneBenchResult benchScene(const fs::path& scenePath, const BenchOptions& opt) {
  Job j;
  j.opt = &opt;
  j.scene = scenePath;
  j.loaded = loadScene(scenePath.string());  // its errors name the file and place
  j.sceneText = readInputFile(scenePath.string());
  if (opt.resolution) {
    j.loaded.camera.width = opt.resolution->first;
    j.loaded.camera.height = opt.resolution->second;
  }
  const std::string stem = scenePath.stem().string();
  j.work = fs::absolute(opt.outDir / (stem + ".bench"));
  j.cache = fs::absolute(opt.outDir / "cache");
  fs::create_directories(j.work);
  j.spectral = toolkitProgram(opt.spectral, "spectral", "build it: cmake --build build --target spectral; or give --spectral PROGRAM");

  SceneBenchResult r;
  r.name = stem;
  r.href = stem + ".bench.html";
  r.loadBefore = loadAverage();
  const Scene& scene = j.loaded;
  const std::string cs = scene.render.colorSpace;
  const GlobalAlgorithm algo = scene.render.algorithm;
  // A radiosity scene: our converged render is the path tracer's (compare's path reference), and
  // our sweeps are the element count (the solve included in every point) and the path tracer's spp.
  const bool radiosity = algo == GlobalAlgorithm::Radiosity;
  const int pathDepth = scene.comparison.value_or(ComparisonSettings{}).pathReference.value_or(PathReferenceSettings{}).maxDepth;
  const std::vector<std::string> pathTraced{"--path-traced", "--max-depth", std::to_string(pathDepth)};
  // A missing POV-Ray fails now, before anything is rendered.
  const bool pov = scene.comparison.value_or(ComparisonSettings{}).reference == ComparisonReference::PovRay && !isRasterAlgorithm(algo);
  if (pov) j.povray = resolveProgram(opt.povray);
  const std::string size = fmt::format("{}×{}", scene.camera.width, scene.camera.height);
  const std::string common = fmt::format("{}|{}|threads-independent", size, j.sceneText);

  // Our converged reference: deterministic, evenly spaced wavelengths (N·spp of them in every
  // pixel), stratified pixel samples, all threads.
  std::vector<std::string> refArgv = oursArgv(j, opt.referenceSpp, opt.referenceWavelengths, "reference.exr", 0);
  // Its own seed, so that its pixel samples are not those of a sweep point at the same count.
  refArgv.insert(refArgv.end(), {"--sampling", "even", "--seed", "2654435769"});
  if (radiosity) refArgv.insert(refArgv.end(), pathTraced.begin(), pathTraced.end());
  const int maxSpp = opt.spp.empty() ? 1 : *std::max_element(opt.spp.begin(), opt.spp.end());
  if (opt.referenceSpp < 4 * maxSpp)
    r.notes.push_back(fmt::format("the reference has {} spp, fewer than 4× the sweep's {}: the last points' error is partly the "
                                  "reference's own noise", opt.referenceSpp, maxSpp));
  const RgbImage oursRef = converged(j, "ours", refArgv, j.work / "reference.exr",
                                     fmt::format("ours|{}|{}|{}|{}|{}", opt.referenceSpp, opt.referenceWavelengths,
                                                 radiosity ? joinedArgv(pathTraced) : "", common, programStamp(j.spectral)),
                                     false, r.notes);

  std::vector<int> counts = opt.wavelengths;
  if (counts.empty()) counts.push_back(scene.render.wavelengths);
  // Each count's series, then the first again with every skip off: what the skips save and cost.
  std::vector<std::pair<int, bool>> series;
  for (int n : counts) series.emplace_back(n, true);
  if (opt.skipsSeries) series.emplace_back(counts.front(), false);
  const SceneAnalysis analysis = analyseScene(scene);
  r.skips = analysis.skips;
  auto ourPoint = [&](const std::string& renderer, const std::string& seriesName, const std::string& setting, double cost,
                      const std::vector<std::string>& argv, const std::string& image) {
    const Run run = runRepeated(argv, j.work, j.work / image, opt.repeats, opt.timeoutSeconds, scenePath, false);
    BenchPoint p = timedPoint(renderer, seriesName, setting, cost, run, opt.repeats);
    p.own = p.ours = errorOf(readRgbImage((j.work / image).string()), oursRef, cs);
    r.points.push_back(p);
    if (!opt.quiet) std::printf("  %-26s %-22s %8.3f s  mean ΔE00 %.4f\n", stem.c_str(), p.setting.c_str(), p.processSeconds, p.own.mean);
  };
  if (radiosity) {
    for (int e : opt.elements) {
      const std::string image = fmt::format("ours_elements{}.exr", e);
      std::vector<std::string> argv = oursArgv(j, scene.render.spp, counts.front(), image, opt.threads);
      argv.insert(argv.end(), {"--elements", std::to_string(e)});
      ourPoint("ours", fmt::format("ours, radiosity ({} solver)", radiositySolverName(scene.render.radiosity.solver)),
               fmt::format("{} elements", e), e, argv, image);
    }
    for (int spp : opt.spp) {
      const std::string image = fmt::format("ours_path_spp{}.exr", spp);
      std::vector<std::string> argv = oursArgv(j, spp, opt.referenceWavelengths, image, opt.threads);
      argv.insert(argv.end(), pathTraced.begin(), pathTraced.end());
      ourPoint("ours", fmt::format("ours, path traced, N = {}", opt.referenceWavelengths), fmt::format("path, {} spp", spp), spp, argv,
               image);
    }
    series.clear();  // the display's spp changes little of a radiosity image: not swept
  }
  for (const auto& [n, skips] : series)
    for (int spp : opt.spp) {
      const std::string image = fmt::format("ours_n{}_spp{}{}.exr", n, spp, skips ? "" : "_noskips");
      ourPoint(skips ? "ours" : kOursNoSkips, fmt::format("ours, N = {}{}", n, skips ? "" : ", skips off"),
               fmt::format("{} spp, N = {}{}", spp, n, skips ? "" : ", skips off"), spp,
               oursArgv(j, spp, n, image, opt.threads, skips), image);
    }
  // The global models' ray tree cut shorter than the scene's max_depth (which the converged
  // renders keep): the error of truncation against the time it saves, both renderers.
  std::vector<int> depths;
  if (isGlobalAlgorithm(algo))
    for (int d : opt.depths)
      if (d >= 0 && d < scene.render.maxDepth) depths.push_back(d);
  for (int d : depths) {
    const std::string image = fmt::format("ours_depth{}.exr", d);
    std::vector<std::string> argv = oursArgv(j, opt.depthSpp, counts.front(), image, opt.threads);
    argv.insert(argv.end(), {"--max-depth", std::to_string(d)});
    ourPoint("ours", fmt::format("ours, max_depth ({} spp)", opt.depthSpp),
             fmt::format("max_depth {}, {} spp", d, opt.depthSpp), d, argv, image);
  }

  if (!pov) {
    r.notes.push_back(fmt::format("POV-Ray not run: the scene's reference is {} (algorithm {})",
                                  comparisonReferenceName(scene.comparison.value_or(ComparisonSettings{}).reference),
                                  globalAlgorithmName(algo)));
  } else {
    PovTranslateOptions po;
    po.colorSpace = cs;
    po.antialias = PovAntialias{1, 0.0, 9, true};
    // Converged in its bands and its radiosity too, so that the sweeps below measure their error.
    const bool dispersive = sceneDisperses(scene);
    if (dispersive) po.dispersionSamples = kConvergedDispersionSamples;
    if (isPhysicalAlgorithm(algo)) po.radiosity = fineRadiosity(scene);
    // Keyed by the SDL and the command line themselves: every setting of the translation (its
    // bands, its radiosity block) is in them.
    const PovTranslation refSdl = translateToPov(scene, po);
    const RgbImage povRef = converged(j, "POV-Ray", povArgv(j, refSdl, "pov_reference.exr", 0), j.work / "pov_reference.exr",
                                      fmt::format("pov|{}|{}|{}|{}", refSdl.sdl, joinedArgv(refSdl.renderArgs), common,
                                                  programStamp(j.povray)),
                                      true, r.notes);
    po.dispersionSamples = 0;
    po.radiosity.reset();
    auto povPoint = [&](const std::string& series, const std::string& setting, double cost, const PovTranslateOptions& o,
                        const std::string& image, const Scene& sc) {
      const Run run = runRepeated(povArgv(j, sc, o, image, opt.threads), j.work, j.work / image, opt.repeats, opt.timeoutSeconds, scenePath, true);
      const RgbImage img = readRgbImage((j.work / image).string());
      BenchPoint p = timedPoint("POV-Ray", series, setting, cost, run, opt.repeats);
      p.own = errorOf(img, povRef, cs);
      p.ours = errorOf(img, oursRef, cs);
      r.points.push_back(p);
      if (!opt.quiet)
        std::printf("  %-26s %-22s %8.3f s  mean ΔE00 %.4f (against ours %.4f)\n", stem.c_str(), p.setting.c_str(), p.processSeconds,
                    p.own.mean, p.ours.mean);
    };
    for (int g : opt.povGrid) {
      PovTranslateOptions o = po;
      o.antialias.reset();
      o.spp = g * g;
      o.jitter = true;
      povPoint("POV-Ray +AM1 grid, jittered", g == 1 ? "-A (1 spp)" : fmt::format("+AM1 +A0 +R{} +J ({} spp)", g, g * g),
               g * g, o, fmt::format("pov_grid{}.exr", g), scene);
    }
    for (double t : opt.povAdaptive) {
      PovTranslateOptions o = po;
      o.antialias = PovAntialias{2, t, 3, false};
      povPoint("POV-Ray +AM2 adaptive", fmt::format("+AM2 +A{:g} +R3", t), 1.0 / t, o, fmt::format("pov_adaptive{:g}.exr", t),
               scene);
    }
    // The other sweeps at a fixed 4×4 jittered grid (our depth sweep's 16 spp).
    PovTranslateOptions fixed = po;
    fixed.antialias.reset();
    fixed.spp = 16;
    fixed.jitter = true;
    for (int d : depths) {
      Scene cut = scene;
      cut.render.maxDepth = d;  // max_trace_level d + 1 (pov_translate.cpp)
      povPoint("POV-Ray max_trace_level (16 spp)",
               fmt::format("max_trace_level {}, 16 spp", d + 1), d, fixed, fmt::format("pov_depth{}.exr", d), cut);
    }
    if (dispersive)
      for (int b : opt.povDispersion) {
        PovTranslateOptions o = fixed;
        o.dispersionSamples = b;
        povPoint("POV-Ray dispersion_samples (16 spp)", fmt::format("dispersion_samples {}, 16 spp", b), b, o,
                 fmt::format("pov_dispersion{}.exr", b), scene);
      }
    if (isPhysicalAlgorithm(algo))
      for (const PovRadiositySetting& rs : opt.povRadiosity) {
        PovTranslateOptions o = fixed;
        o.radiosity = convergedPovRadiosity(scene);
        o.radiosity->count = rs.count;
        o.radiosity->errorBound = rs.errorBound;
        povPoint("POV-Ray radiosity (16 spp)", fmt::format("count {}, error_bound {:g}, 16 spp", rs.count, rs.errorBound),
                 rs.count / rs.errorBound, o, fmt::format("pov_radiosity{}_{:g}.exr", rs.count, rs.errorBound), scene);
      }
  }
  r.loadAfter = loadAverage();

  std::vector<std::string> settings{
      fmt::format("size {}; {} thread(s) in every swept run, both renderers", size, opt.threads),
      fmt::format("times: the median of {} runs; the process's wall time (start-up and image write included) and the render "
                  "alone (ours: 'render time' printed by spectral render --print-time, scene load to film; POV-Ray: its "
                  "parse + bounding + photon + radiosity + trace times)",
                  opt.repeats),
      fmt::format("our converged reference: {} spp, {} wavelengths evenly spaced (sampling \"even\"), stratified pixel samples, all threads",
                  opt.referenceSpp, opt.referenceWavelengths),
      "POV-Ray's converged render: method 1, +A0 +R9 +J (81 jittered samples per pixel, its largest grid), all threads" +
          std::string(sceneDisperses(scene) ? "; its refracting dispersive interiors at dispersion_samples " +
                                                  std::to_string(kConvergedDispersionSamples)
                                            : "") +
          (isPhysicalAlgorithm(algo) ? "; its radiosity at count 1000, error_bound 0.3, pretrace_end 0.004, nearest_count 10, "
                                       "minimum_reuse 0.005"
                                     : ""),
      fmt::format("the depth sweep (global models: ours --max-depth at {} spp, POV-Ray max_trace_level at a 4×4 jittered grid) "
                  "and POV-Ray's dispersion_samples and radiosity sweeps (at the 4×4 grid) run below the scene's own settings",
                  opt.depthSpp),
      fmt::format("machine load (1-minute average): {:.2f} before, {:.2f} after", r.loadBefore, r.loadAfter)};
  const std::string html = benchPageHtml(r, scene.description, settings);
  writeFilesAtomically({{opt.outDir / (stem + ".bench.csv"), benchCsv(r.points)}, {opt.outDir / r.href, html}});
  return r;
}

}  // namespace spectral::compare
