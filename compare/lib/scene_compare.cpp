#include "scene_compare.h"

#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "block_mean.h"
#include "film_image.h"
#include "spectral/radiosity/radiosity_frame.h"
#include "gl_translate.h"
#include "pov_times.h"
#include "pov_translate.h"
#include "process.h"
#include "text_files.h"
#include "spectral/core/elapsed.h"
#include "spectral/raster/render_frame.h"
#include "spectral/render/path_pixel_error.h"
#include "spectral/render/renderer.h"
#include "spectral/scene/scene_loader.h"

namespace spectral::compare {
namespace fs = std::filesystem;

Agreement agreementOf(const spectral::ComparisonLimits& c) {
  Agreement a;
  a.maxMeanDeltaE = c.maxMeanDeltaE;
  a.maxP99DeltaE = c.maxP99DeltaE;
  a.maxMaxDeltaE = c.maxMaxDeltaE;
  a.maxFractionOver = c.maxFractionOver;
  a.minSsim = c.minSsim;
  a.minPsnr = c.minPsnr;
  a.reason = c.reason;
  return a;
}

namespace {

// What the reference renderer gave: its image and what the report says about it.
struct ReferenceRender {
  RgbImage image;
  RenderInfo info;
  FidelityTable fidelity;
  std::string sceneFile, name, fidelityOf;
  double relativeError = -1;  // our path tracer's: the image mean of its relative standard error
};

// What is compared and shown for a compare block's "block" > 1: both images as the means of
// block × block pixels, and each side's settings saying so.
void compareInBlocks(int block, RgbImage& a, RgbImage& b, RenderInfo& ia, RenderInfo& ib) {
  if (block <= 1) return;
  a = blockMean(a, block);
  b = blockMean(b, block);
  const std::string as = fmt::format("means of {0}×{0} pixel blocks", block);
  ia.settings.push_back({"compared as", as});
  ib.settings.push_back({"compared as", as});
}

ReferenceRender renderPovRay(const Scene& scene, const fs::path& scenePath, const fs::path& work, const std::string& povray,
                             const SceneCompareOptions& opt, int spp, bool jitter) {
  PovTranslateOptions po;
  po.colorSpace = scene.render.colorSpace;
  po.spp = spp;
  po.jitter = jitter;
  const PovTranslation pov = translateToPov(scene, po);
  const fs::path povFile = work / "scene.pov";
  writeFileAtomically(povFile, pov.sdl);
  writePovImages(pov, work);
  std::vector<std::string> argv{povray, "-D", "-V", "+FE", "+Opov.exr", "+Iscene.pov"};
  argv.insert(argv.end(), pov.renderArgs.begin(), pov.renderArgs.end());
  if (opt.threads > 0) argv.push_back(fmt::format("+WT{}", opt.threads));
  const ProcessResult pr = runProcess(argv, work.string(), opt.povTimeoutSeconds);
  checkRun(pr, scenePath, "POV-Ray", opt.povray, work / "pov.exr", opt.povTimeoutSeconds);
  ReferenceRender r;
  r.image = readRgbImage((work / "pov.exr").string());
  r.info.label = "POV-Ray 3.7";
  r.info.source = (work / "pov.exr").string();
  // The render alone from POV-Ray's own statistics (as ours is timed in process); the whole
  // process beside it.
  const PovTimes times = parsePovTimes(pr.output);
  r.info.seconds = times.found ? times.renderSeconds() : pr.seconds;
  r.info.command = joinedArgv(argv);
  r.info.settings = {{"scene", povFile.string()}};
  if (times.found)
    r.info.settings.push_back({"times (POV-Ray's statistics)",
                               fmt::format("parse {:.3f} s, bounding {:.3f} s, photons {:.3f} s, radiosity {:.3f} s, trace {:.3f} s; "
                                           "{:.2f} CPU-s",
                                           times.parse, times.bounding, times.photon, times.radiosity, times.trace, times.cpu)});
  r.info.settings.push_back({"whole process", fmt::format("{:.3f} s wall (start-up, options, image write included)", pr.seconds)});
  r.info.messages = pr.output;
  r.fidelity = pov.fidelity;
  r.sceneFile = povFile.string();
  r.name = r.fidelityOf = "POV-Ray";
  return r;
}

// The glref program: the given one, else the one built next to the running program, else PATH.
std::string glrefProgram(const std::string& given) {
  return toolkitProgram(given, "glref", "build it: cmake --build build --target glref; or give --glref PROGRAM");
}

ReferenceRender renderOpenGL(const Scene& scene, const fs::path& scenePath, const fs::path& work, const std::string& glref,
                             const SceneCompareOptions& opt, int spp) {
  GlTranslateOptions go;
  go.colorSpace = scene.render.colorSpace;
  go.spp = spp;
  go.flat = std::string(spectral::globalAlgorithmName(scene.render.algorithm)) == "flat";
  const GlTranslation gl = translateToGl(scene, go);
  const fs::path glFile = work / "scene.gl.json";
  writeFileAtomically(glFile, gl.json);
  const fs::path image = work / "gl.exr";
  std::error_code ec;
  fs::remove(image, ec);  // a stale image must not pass for this run's
  const std::vector<std::string> argv{glref, "scene.gl.json", "-o", "gl.exr"};
  const ProcessResult pr = runProcess(argv, work.string(), opt.povTimeoutSeconds);
  checkRun(pr, scenePath, "the OpenGL reference (glref)", glref, image, opt.povTimeoutSeconds);
  ReferenceRender r;
  r.image = readRgbImage(image.string());
  r.info.label = "OpenGL 1.x fixed function (Mesa llvmpipe, OSMesa)";
  r.info.source = image.string();
  r.info.seconds = pr.seconds;  // glref's whole process: it prints no times of its own
  r.info.command = joinedArgv(argv);
  r.info.settings = {{"scene", glFile.string()},
                     {"render time", "glref's whole process (it prints no times of its own)"},
                     {"triangles", std::to_string(gl.triangles)},
                     {"lights", std::to_string(gl.lights)},
                     {"shade model", go.flat ? "GL_FLAT (face normals, provoking vertex)" : "GL_SMOOTH (perspective-correct)"},
                     {"pixel samples", fmt::format("{0}×{0} strata centres, averaged", gl.samplesPerSide)}};
  r.info.messages = pr.output;
  r.fidelity = gl.fidelity;
  r.sceneFile = glFile.string();
  r.name = r.fidelityOf = "OpenGL";
  return r;
}

// One of our own renders as a reference: rendered and timed (the renderer's set-up included),
// its image in the working space written to `file`.
struct OwnRender {
  ReferenceRender ref;
  std::shared_ptr<const Film> film;
  int threads = 0;
};
OwnRender renderOwn(const Scene& traced, const RenderOptions& ro, const fs::path& file, const std::string& colorSpace,
                    std::string label) {
  const auto t0 = std::chrono::steady_clock::now();
  Renderer renderer(traced, ro);
  OwnRender o;
  o.film = std::make_shared<const Film>(renderer.render());
  o.ref.info.seconds = secondsSince(t0);
  o.threads = renderer.stats().threads;
  o.ref.image = workingSpaceImage(*o.film, colorSpace);
  o.ref.image.source = file.string();
  writeRgbImage(o.ref.image.source, o.ref.image);
  o.ref.info.label = std::move(label);
  o.ref.info.source = o.ref.image.source;
  return o;
}

ReferenceRender renderRayTracer(const Scene& scene, const fs::path& work, const RenderOptions& ro) {
  Scene traced = scene;
  traced.render.algorithm = spectral::GlobalAlgorithm::Local;
  OwnRender own = renderOwn(traced, ro, work / "raytracer.exr", scene.render.colorSpace,
                            "ours, ray traced (algorithm local, with shadows)");
  ReferenceRender r = std::move(own.ref);
  r.info.settings = {{"algorithm", "local (the ray tracer)"},
                     {"wavelengths", std::to_string(ro.wavelengths)},
                     {"samples per pixel", std::to_string(ro.spp)},
                     {"threads", std::to_string(own.threads)}};
  const std::string algo = spectral::globalAlgorithmName(scene.render.algorithm);
  r.fidelity.add("lights and local models", Fidelity::Exact, "the same code (spectral/models) evaluated per pixel");
  r.fidelity.add("camera and pixel samples", Fidelity::Exact, "the same camera and sub-pixel samples");
  if (algo != "local") {
    r.fidelity.add("geometry", Fidelity::Approximate,
                   "the ray tracer sees the true spheres and planes, the " + algo + " path their tessellation");
    r.fidelity.add("shadows", Fidelity::None, "the ray tracer casts shadows; the scan-line path has none");
  }
  r.name = "ray tracer";
  r.fidelityOf = "ray tracer";
  return r;
}

// A radiosity scene's second reference: our path tracer on the same scene file (the compare
// block's path_reference), unbiased for the same light transport, with its standard error.
ReferenceRender renderPathReference(const Scene& scene, const fs::path& work, const spectral::PathReferenceSettings& ps,
                                    const RenderOptions& base, int sppOverride) {
  Scene traced = scene;
  traced.render.algorithm = spectral::GlobalAlgorithm::Path;
  traced.render.maxDepth = ps.maxDepth;
  RenderOptions ro = base;
  ro.spp = sppOverride > 0 ? sppOverride : ps.spp;
  ro.wavelengths = ps.wavelengths;
  ro.pixelSampling = PixelSampling::Jitter;  // unbiased pixel integral (stratified by the sampler)
  ro.pixelErrors = true;
  OwnRender own = renderOwn(traced, ro, work / "path_reference.exr", scene.render.colorSpace, "ours, path traced (the reference)");
  const PixelErrorFilm errors(*own.film);
  ReferenceRender r = std::move(own.ref);
  r.relativeError = errors.meanRelativeError();
  r.info.settings = {{"algorithm", "path (NEE + MIS, Russian roulette; unbiased)"},
                     {"wavelengths", std::to_string(ro.wavelengths)},
                     {"samples per pixel", std::to_string(ro.spp)},
                     {"max depth", std::to_string(ps.maxDepth)},
                     {"seed", std::to_string(ro.seed)},
                     {"threads", std::to_string(own.threads)},
                     {"standard error", fmt::format("{:.2f} % of the luminance, image mean (per pixel, before any block means)",
                                                    100.0 * r.relativeError)}};
  r.fidelity.add("light transport", Fidelity::Exact,
                 "the same scene file, the same Lambertian reflectances, sources and physical units (FORMAT.md)");
  r.fidelity.add("spectra", Fidelity::Exact, "the path tracer's wavelengths against radiosity's 32 bins over 360–830 nm");
  r.fidelity.add("discretisation", Fidelity::Approximate,
                 "radiosity: piecewise-constant elements, Gouraud display of vertex radiosities; the path tracer: none");
  r.fidelity.add("noise", Fidelity::Approximate, "Monte-Carlo noise of the reference (its standard error, above)");
  r.name = "path tracer";
  r.fidelityOf = "path tracer";
  return r;
}

}  // namespace

SceneCompareResult compareScene(const fs::path& scenePath, const SceneCompareOptions& opt) {
  const auto loadStart = std::chrono::steady_clock::now();
  const Scene scene = loadScene(scenePath.string());
  const double loadSeconds = secondsSince(loadStart);
  const spectral::ComparisonSettings cb = scene.comparison.value_or(spectral::ComparisonSettings{});
  const spectral::ComparisonReference reference = opt.reference.value_or(cb.reference);
  // A missing reference program fails now, before anything is rendered or written; relative to
  // the current folder, not to the work folder it runs in.
  std::string program;
  if (reference == spectral::ComparisonReference::PovRay) program = resolveProgram(opt.povray);
  if (reference == spectral::ComparisonReference::OpenGL) program = glrefProgram(opt.glref);
  const std::string stem = scenePath.stem().string();
  const Agreement agreement = agreementOf(cb);
  const int spp = opt.spp > 0 ? opt.spp : cb.spp, block = cb.block;
  bool jitter = opt.jitter || cb.jitter.value_or(false);
  fs::create_directories(opt.outDir);
  const fs::path work = opt.outDir / (stem + ".files");
  fs::create_directories(work);

  // Ours.
  RenderOptions ro = RenderOptions::fromScene(scene.render);
  if (spp > 0) ro.spp = spp;
  // Without jitter both renderers sample the same sub-pixel grid (POV-Ray's +J0 supersampling,
  // glref's shifted projections and our strata centres), so that antialiasing noise does not
  // mask model differences; this needs a square number of samples of at most 9 × 9 (POV-Ray's
  // +R limit).
  const int root = static_cast<int>(std::lround(std::sqrt(static_cast<double>(ro.spp))));
  // (POV-Ray's single sample is left to jitter as before; glref's is the pixel centre.)
  const bool oneCentre = ro.spp == 1 && reference != spectral::ComparisonReference::PovRay;
  if (!jitter && (ro.spp > 1 || oneCentre) && root * root == ro.spp && root <= 9) ro.pixelSampling = PixelSampling::Grid;
  else jitter = true;
  if (reference == spectral::ComparisonReference::OpenGL && jitter)
    throw std::runtime_error(fmt::format("{}: the OpenGL reference samples the fixed grid of strata centres: it needs a square "
                                         "number of samples per pixel up to 81 and no jitter (got {} spp{})",
                                         scenePath.string(), ro.spp, opt.jitter || cb.jitter.value_or(false) ? ", jitter on" : ""));
  ro.threads = opt.threads;
  ro.progress = !opt.quiet;
  // ray tracer or rasteriser by render.algorithm; "radiosity" solved and drawn by spectral/radiosity.
  // Timed from the scene load to the film (acceleration structure and any solve included), as
  // POV-Ray's parse + trace times are.
  const auto renderStart = std::chrono::steady_clock::now();
  std::optional<spectral::radiosity::RadiosityFrame> radiosityFrame;
  if (scene.render.algorithm == spectral::GlobalAlgorithm::Radiosity)
    radiosityFrame.emplace(spectral::radiosity::renderRadiosityFrame(scene, ro));
  const RenderedFrame frame = radiosityFrame ? std::move(radiosityFrame->frame) : renderFrame(scene, ro);
  const double oursSeconds =
      loadSeconds + secondsSince(renderStart);
  RgbImage ours = workingSpaceImage(frame.film, scene.render.colorSpace);
  ours.source = (work / "ours.exr").string();
  writeRgbImage(ours.source, ours);

  // The reference, from the same scene.
  ReferenceRender ref;
  switch (reference) {
    case spectral::ComparisonReference::PovRay: ref = renderPovRay(scene, scenePath, work, program, opt, ro.spp, jitter); break;
    case spectral::ComparisonReference::OpenGL: ref = renderOpenGL(scene, scenePath, work, program, opt, ro.spp); break;
    case spectral::ComparisonReference::RayTracer: ref = renderRayTracer(scene, work, ro); break;
  }
  RgbImage reference_ = std::move(ref.image);

  ReportPage page;
  page.title = stem;
  page.sceneFile = scenePath.string();
  page.description = scene.description;
  page.test.label = radiosityFrame ? "ours (spectral radiosity)" : "ours (spectral)";
  page.test.source = ours.source;
  page.test.seconds = oursSeconds;
  const char* samples = !jitter ? "the strata centres (fixed grid, as POV-Ray's +J0)" : "stratified, jittered";
  if (reference == spectral::ComparisonReference::OpenGL) samples = "the strata centres (fixed grid, as glref's)";
  page.test.settings = {{"algorithm", spectral::globalAlgorithmName(scene.render.algorithm)},
                        {"wavelengths", std::to_string(ro.wavelengths)},
                        {"samples per pixel", std::to_string(ro.spp)},
                        {"seed", std::to_string(ro.seed)},
                        {"threads", std::to_string(frame.stats.threads)},
                        {"working space", scene.render.colorSpace},
                        {"pixel samples", samples}};
  if (reference == spectral::ComparisonReference::PovRay && !radiosityFrame)
    page.test.settings.erase(page.test.settings.begin());
  if (radiosityFrame) {
    const auto& sol = radiosityFrame->solution;
    page.test.settings.push_back(
        {"radiosity", fmt::format("{} elements, {} {}, unshot {:.3g} %; solve {:.2f} s (form factors {:.2f} s)", sol.elements,
                                  sol.iterations, sol.settings.solver == spectral::RadiositySolver::Progressive ? "shots" : "sweeps",
                                  100.0 * sol.residual, sol.seconds, sol.formFactorSeconds)});
  }
  page.test.settings.push_back({"render time", fmt::format("{:.3f} s: scene load {:.3f} s, then {}the render", oursSeconds,
                                                           loadSeconds, radiosityFrame ? "the solve and " : "")});
  page.reference = ref.info;
  page.fidelity = ref.fidelity;
  page.fidelityOf = ref.fidelityOf;
  page.referenceName = ref.name;
  page.indexHref = "index.html";
  CompareOptions cmp;
  cmp.colorSpace = scene.render.colorSpace;
  SceneCompareResult r;

  // A radiosity scene: also against our path-traced reference (the compare block's
  // path_reference), on a page and an index row of its own, DIR/<stem>.path.html.
  if (radiosityFrame) {
    const spectral::PathReferenceSettings ps = cb.pathReference.value_or(spectral::PathReferenceSettings{});
    ReferenceRender path = renderPathReference(scene, work, ps, ro, opt.pathSpp);
    ReportPage pp = page;
    pp.title = stem + " · path tracer";
    pp.reference = path.info;
    pp.fidelity = path.fidelity;
    pp.fidelityOf = path.fidelityOf;
    pp.referenceName = path.name;
    pp.notes.push_back(fmt::format("The second comparison of this radiosity scene: against our own path tracer, whose "
                                   "standard error is {:.2f} % of the luminance, image mean (per pixel, before any block "
                                   "means). The comparison against POV-Ray: {}.html.",
                                   100.0 * path.relativeError, stem));
    if (!ps.reason.empty()) pp.notes.push_back("Limits: " + ps.reason);
    page.notes.push_back(fmt::format("The same render against our path-traced reference: {}.path.html.", stem));
    RgbImage a = ours, b = std::move(path.image);
    compareInBlocks(ps.block, a, b, pp.test, pp.reference);
    Agreement limits = agreementOf(ps);
    r.pathReport = writeSceneReport(opt.outDir, stem + ".path", pp, a, b, cmp, limits);
    r.pathReport->row.name = pp.title;
    r.secondsPathReference = path.info.seconds;
  }

  compareInBlocks(block, ours, reference_, page.test, page.reference);
  r.report = writeSceneReport(opt.outDir, stem, page, ours, reference_, cmp, agreement);
  r.povFile = ref.sceneFile;
  r.referenceName = ref.name;
  r.fidelity = ref.fidelity;
  r.secondsOurs = oursSeconds;
  r.secondsPov = ref.info.seconds;
  return r;
}

}  // namespace spectral::compare
