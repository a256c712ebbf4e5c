// spectral render SCENE -o OUT.exr [--png OUT.png] [--spectral-exr OUT.exr] [--wavelengths N]
//                [--spp N] [--seed S] [--threads N] [--quiet] [--ocio CONFIG] [--color-space CS]
//                [--display D] [--view V] [--sampling visible|uniform|even] [--pixel jitter|center|grid]
//                [--spectral-bins B] [--stderr-exr OUT.stderr.exr] [--solution SOLUTION.json]
// "algorithm": "path" also writes the per-pixel standard error (path_pixel_error.h) beside the
// image, OUT.stderr.exr unless --stderr-exr names it, and prints the mean relative standard error.
// Values given on the command line override the scene file's "render" block.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../core/wavelength_counts.h"
#include "commands.h"
#include "spectral/color/colorimetry.h"
#include "spectral/core/elapsed.h"
#include "spectral/io/atomic_write.h"
#include "spectral/io/image_plugin.h"
#include "spectral/mpi/distributed_render.h"
#include "spectral/io/color_pipeline.h"
#include "spectral/io/display_output.h"
#include "spectral/io/exr_output.h"
#include "spectral/io/film.h"
#include "spectral/io/spectral_exr.h"
#include "spectral/radiosity/radiosity_frame.h"
#include "spectral/raster/render_frame.h"
#include "spectral/render/renderer.h"
#include "spectral/scene/scene_loader.h"

namespace spectral::cli {
namespace {

struct RenderArgs {
  std::string scene, exr, png, spectralExr, stderrExr;
  std::optional<int> wavelengths, spp, threads;
  std::optional<std::string> seed;  // checked by seedValidator
  std::optional<std::string> sampling;
  std::string pixel = "jitter";
  int spectralBins = 47;  // 10 nm bins over 360–830 nm
  bool quiet = false;
  std::vector<int> resolution;  // W H, overriding the scene's camera.resolution
  bool printTime = false;  // print the render alone's time on stdout (compare bench reads it)
  bool noSkips = false;    // every skip of scene_analysis.h off (to measure what they save)
  std::optional<int> maxDepth;  // overrides render.max_depth (compare bench sweeps it)
  std::optional<int> elements;  // overrides render.radiosity.elements (compare bench sweeps it)
  bool pathTraced = false;      // a radiosity scene through the path tracer (its reference)
  std::string ocio, colorSpace, display, view;
  std::string solution;  // "radiosity": draw this solution file instead of solving
};

std::string lowerExtension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

void requireExtension(const std::string& path, const char* option, std::initializer_list<const char*> exts) {
  const std::string e = lowerExtension(path);
  for (const char* x : exts)
    if (e == x) return;
  std::string list;
  for (const char* x : exts) list += (list.empty() ? "" : ", ") + std::string(x);
  throw std::invalid_argument(fmt::format("{} '{}': expected a file ending in {}", option, path, list));
}

WavelengthSampling parseSampling(const std::string& s) {
  if (s == "visible") return WavelengthSampling::Visible;
  if (s == "uniform") return WavelengthSampling::Uniform;
  if (s == "even") return WavelengthSampling::Even;
  throw std::invalid_argument(fmt::format("--sampling '{}': expected visible, uniform or even", s));
}

// The scene's render.white (a spectrum) applied to XYZ before the pipeline: the pipeline itself
// takes a named white only, so the film's XYZ is adapted here from the scene white to D65, the
// white of the OCIO reference space (x, y = 0.3127, 0.3290, IEC 61966-2-1), and the pipeline is
// told to adapt no further.
void adaptImage(ImageBuffer& xyz, const Imath::M33d& m) {
  for (size_t p = 0; p < xyz.pixelCount(); ++p) {
    float* v = &xyz.data[p * 3];
    const Imath::V3d r = mul(m, Imath::V3d(v[0], v[1], v[2]));
    v[0] = static_cast<float>(r.x);
    v[1] = static_cast<float>(r.y);
    v[2] = static_cast<float>(r.z);
  }
}

// A seed as the scene file takes it: a decimal integer from 0 to 2^32 − 1, nothing else.
std::optional<std::uint32_t> parseSeed(const std::string& s) {
  if (s.empty() || s.size() > 10 || s.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  const unsigned long long v = std::stoull(s);
  if (v > 4294967295ULL) return std::nullopt;
  return static_cast<std::uint32_t>(v);
}

// Every pixel of the film must be a finite colour: a non-finite one is a defect of the renderer
// (the models saturate instead of overflowing), reported here rather than written.
void requireFinite(const ImageBuffer& xyz) {
  for (int y = 0; y < xyz.height; ++y)
    for (int x = 0; x < xyz.width; ++x)
      for (int c = 0; c < xyz.channels; ++c)
        if (!std::isfinite(xyz.at(x, y, c)))
          throw std::runtime_error(fmt::format(
              "pixel ({}, {}) is not a finite colour (XYZ = {}, {}, {}); nothing was written", x, y, xyz.at(x, y, 0),
              xyz.at(x, y, 1), xyz.at(x, y, 2)));
}

int runRender(const RenderArgs& a) {
  requireExtension(a.exr, "-o", {".exr"});
  if (!a.png.empty()) requireExtension(a.png, "--png", {".png", ".jpg", ".jpeg"});
  if (!a.spectralExr.empty()) requireExtension(a.spectralExr, "--spectral-exr", {".exr"});
  if (!a.stderrExr.empty()) requireExtension(a.stderrExr, "--stderr-exr", {".exr"});
  // Every output is checked before anything is rendered, written to a temporary beside its
  // target after the render, and the set is renamed into place only when all are written.
  AtomicWriteSet outputs;
  outputs.add(a.exr);
  if (!a.png.empty()) outputs.add(a.png);
  if (!a.spectralExr.empty()) outputs.add(a.spectralExr);

  const auto loadStart = std::chrono::steady_clock::now();
  Scene scene = loadScene(a.scene);
  if (!a.resolution.empty()) {
    scene.camera.width = a.resolution[0];
    scene.camera.height = a.resolution[1];
    if (static_cast<long long>(a.resolution[0]) * a.resolution[1] > kMaxImagePixels)
      throw std::invalid_argument(fmt::format("--resolution {} {}: more than {} pixels", a.resolution[0], a.resolution[1], kMaxImagePixels));
  }
  if (a.elements) {
    if (scene.render.algorithm != GlobalAlgorithm::Radiosity)
      throw std::invalid_argument(fmt::format("--elements: the scene's render.algorithm is \"{}\", not \"radiosity\"",
                                              globalAlgorithmName(scene.render.algorithm)));
    scene.render.radiosity.elements = *a.elements;
  }
  if (a.pathTraced) {
    if (scene.render.algorithm != GlobalAlgorithm::Radiosity && scene.render.algorithm != GlobalAlgorithm::Path)
      throw std::invalid_argument(fmt::format("--path-traced: for radiosity scenes (Lambertian transport); the scene's "
                                              "render.algorithm is \"{}\"", globalAlgorithmName(scene.render.algorithm)));
    if (!a.solution.empty()) throw std::invalid_argument("--path-traced draws no radiosity solution: leave --solution out");
    scene.render.algorithm = GlobalAlgorithm::Path;
  }
  if (a.maxDepth) scene.render.maxDepth = *a.maxDepth;
  // The path tracer's standard errors: OUT.stderr.exr beside OUT.exr unless named.
  std::string stderrExr = a.stderrExr;
  if (stderrExr.empty() && scene.render.algorithm == GlobalAlgorithm::Path)
    stderrExr = (std::filesystem::path(a.exr).parent_path() / (std::filesystem::path(a.exr).stem().string() + ".stderr.exr")).string();
  if (!stderrExr.empty()) outputs.add(stderrExr);

  RenderOptions opt = RenderOptions::fromScene(scene.render);
  if (a.wavelengths) opt.wavelengths = *a.wavelengths;
  if (a.spp) opt.spp = *a.spp;
  if (a.seed) opt.seed = *parseSeed(*a.seed);
  if (a.threads) opt.threads = *a.threads;
  if (a.sampling) opt.sampling = parseSampling(*a.sampling);
  opt.pixelSampling = a.pixel == "center" ? PixelSampling::Center : a.pixel == "grid" ? PixelSampling::Grid : PixelSampling::Jitter;
  opt.progress = !a.quiet;
  if (a.noSkips) opt.skip = SkipOptions::allOff();
  opt.spectralBins = a.spectralExr.empty() ? 0 : a.spectralBins;
  if (!stderrExr.empty()) {
    if (isRasterAlgorithm(scene.render.algorithm))
      throw std::invalid_argument("--stderr-exr: the scan-line path keeps no per-pixel standard error (the ray tracer does)");
    opt.pixelErrors = true;
  }

  // The colour pipeline is built before rendering, so that a wrong colour space, display or view
  // fails at once rather than after the render.
  ColorOptions co;
  co.ocioConfigPath = a.ocio;
  co.workingSpace = a.colorSpace.empty() ? scene.render.colorSpace : a.colorSpace;
  co.display = a.display;
  co.view = a.view;
  co.observer = opt.observer;
  co.adaptation = scene.render.adaptation;
  co.sceneWhite = "none";  // render.white, when given, is applied below
  std::optional<Imath::M33d> adapt;
  if (scene.render.white && scene.render.adaptation != AdaptationMethod::None)
    adapt = adaptationMatrix(whiteXyz(*scene.render.white, opt.observer), xyYToXyz(Chromaticity{0.3127, 0.3290}, 1.0),
                             scene.render.adaptation);
  const auto pipelineStart = std::chrono::steady_clock::now();
  const ColorPipeline pipeline(co);
  const double pipelineSeconds = secondsSince(pipelineStart);  // not the render's: taken off its time below

  // Ray tracer or rasteriser, by render.algorithm; under mpirun the ranks share the frame and
  // rank 0 alone writes it (spectral/mpi/distributed_render.h). "radiosity" solves (or reads
  // --solution) and draws through the rasteriser (spectral/radiosity/radiosity_frame.h); under
  // mpirun every rank solves it and rank 0 writes.
  const ProcessGroup& group = processGroup();
  if (group.distributed())
    std::fprintf(stderr, "spectral: %s: rendering %s (%s)\n", group.label().c_str(), a.scene.c_str(), renderPathName(scene).c_str());
  std::optional<radiosity::DisplaySolution> loaded;
  if (!a.solution.empty()) {
    if (scene.render.algorithm != GlobalAlgorithm::Radiosity)
      throw std::invalid_argument(fmt::format("--solution '{}': the scene's render.algorithm is \"{}\", not \"radiosity\"", a.solution,
                                              globalAlgorithmName(scene.render.algorithm)));
    loaded = radiosity::readSolution(a.solution);
  }
  std::optional<radiosity::RadiosityFrame> rad;
  if (scene.render.algorithm == GlobalAlgorithm::Radiosity) rad = radiosity::renderRadiosityFrame(scene, opt, loaded ? &*loaded : nullptr);
  const RenderedFrame frame = rad ? std::move(rad->frame) : renderFrameShared(scene, opt, group);
  // Neither the colour pipeline nor loading the image module (for a texture) is the render's.
  const double renderSeconds = secondsSince(loadStart) - pipelineSeconds - imagePluginLoadSeconds();
  if (group.rank != 0) return 0;
  const Film& film = frame.film;
  if (group.distributed() && !a.quiet)
    std::fprintf(stderr, "spectral: %d ranks: %.3f s for the frame, %.2f MB of tile sums gathered on rank 0\n", group.size,
                 frame.stats.seconds, static_cast<double>(frame.stats.bytesGathered) / 1e6);

  ImageBuffer xyz = film.xyzImage();
  if (adapt) adaptImage(xyz, *adapt);
  requireFinite(xyz);
  if (!a.png.empty()) writeDisplayImage(a.png, xyz, pipeline, &outputs);
  if (!a.spectralExr.empty()) {
    ImageBuffer preview = xyz;
    pipeline.toWorkingSpace(preview);
    const ImageBuffer bins = film.binImage();
    std::vector<double> wl;
    for (int b = 0; b < film.options().spectralBins; ++b) wl.push_back(film.binCenter(b));
    writeSpectralExr(a.spectralExr, bins, wl, preview, pipeline.workingSpaceChromaticities(), &outputs);
  }
  writeLinearExr(a.exr, std::move(xyz), pipeline, &outputs);  // xyz's last use: converted in place
  if (!stderrExr.empty() && frame.errors)
    writeRgbExr(stderrExr, frame.errors->image(), std::nullopt,
                {{"standardError", "R, G, B hold the standard errors of the pixel's CIE X, Y, Z (Y = 1 for unit radiance; "
                              "spectral/render/path_pixel_error.h)"}},
                &outputs);
  outputs.commit();
  // The render alone, as compare's reports count it: scene load (textures decoded), acceleration
  // structure, any solve and the render; not the process's start-up (nor the image module's
  // dynamic linking when a texture first needs it), the colour pipeline or the image writes.
  if (a.printTime) std::printf("render time: %.6f s (scene load to film)\n", renderSeconds);
  if (frame.errors && !a.quiet) {
    std::fprintf(stderr, "standard error: mean relative %.3g %% (sum of sigma_Y / sum of Y over the image)%s\n",
                 100.0 * frame.errors->meanRelativeError(),
                 frame.errors->complete() ? "" : "; some pixels have fewer than 2 samples: their error is unknown (written as 0)");
  }

  if (!a.quiet && isatty(STDERR_FILENO)) {
    const FrameStats& st = frame.stats;
    if (st.raster)
      std::fprintf(stderr, "%dx%d, %d spp, %d wavelengths, %d threads: %.2f s, %llu triangles, %llu shading points (%s)\n",
                   film.width(), film.height(), opt.spp, opt.wavelengths, st.threads, st.seconds,
                   static_cast<unsigned long long>(st.raster->triangles),
                   static_cast<unsigned long long>(st.rays.shadingPoints), renderPathName(scene).c_str());
    if (rad)
      std::fprintf(stderr, "radiosity: %d elements, %d iterations, residual %.3g, solve %.2f s (%s)\n", rad->solution.elements,
                   rad->solution.iterations, rad->solution.residual, rad->solution.seconds,
                   rad->solved ? "solved now" : "read from the solution file");
    if (st.raster && scene.render.algorithm == GlobalAlgorithm::FastPhong)
      std::fprintf(stderr, "fast Phong: screen triangles × passes shaded Gouraud %llu, fast %llu, exact %llu; largest stated bound %.3g\n",
                   static_cast<unsigned long long>(st.raster->fastPhongGouraud),
                   static_cast<unsigned long long>(st.raster->fastPhongFast),
                   static_cast<unsigned long long>(st.raster->fastPhongExact), st.raster->fastPhongMaxBound);
    if (!st.raster)
      std::fprintf(stderr, "%dx%d, %d spp, %d wavelengths, %d threads: %.2f s, %llu camera + %llu shadow rays\n",
                   film.width(), film.height(), opt.spp, opt.wavelengths, st.threads, st.seconds,
                   static_cast<unsigned long long>(st.rays.camera), static_cast<unsigned long long>(st.rays.shadow));
  }
  return 0;
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "render a scene file to a linear EXR (and a display image)");
  cmd->add_option("scene", args->scene, "scene file (JSON)")->required();
  cmd->add_option("-o,--output", args->exr, "linear EXR in the working colour space")->required();
  cmd->add_option("--png", args->png, "display image (PNG or JPEG) through OpenColorIO");
  cmd->add_option("--spectral-exr", args->spectralExr, "spectral EXR (Fichet et al. 2021 layout)");
  cmd->add_option("--stderr-exr", args->stderrExr,
                  "per-pixel standard error of CIE X, Y, Z as R, G, B (path: OUT.stderr.exr by default)");
  cmd->add_option("--spectral-bins", args->spectralBins, "radiance bins of the spectral EXR over 360-830 nm")
      ->check(CLI::Range(1, 471));
  cmd->add_option("--wavelengths", args->wavelengths, "wavelengths per ray: " + supportedWavelengthCountsText())
      ->check(CLI::IsMember(std::vector<int>(kSupportedWavelengthCounts.begin(), kSupportedWavelengthCounts.end())));
  cmd->add_option("--spp", args->spp, "samples per pixel")->check(CLI::Range(1, kMaxSpp));
  cmd->add_option("--seed", args->seed, "random seed, 0 to 4294967295 (same seed, same image, whatever the threads)")
      ->check(CLI::Validator(
          [](std::string& s) {
            return parseSeed(s) ? std::string() : "expected an integer from 0 to 4294967295, got '" + s + "'";
          },
          "SEED"));
  cmd->add_option("--threads", args->threads, fmt::format("render threads, 0 (all) to {}", kMaxThreads))
      ->check(CLI::Range(0, kMaxThreads));
  cmd->add_option("--sampling", args->sampling, "wavelength sampling: visible, uniform or even")
      ->check(CLI::IsMember({"visible", "uniform", "even"}));
  cmd->add_option("--pixel", args->pixel, "pixel sampling: jitter (stratified), center, or grid (the strata centres)")
      ->check(CLI::IsMember({"jitter", "center", "grid"}));
  cmd->add_option("--solution", args->solution, "render.algorithm \"radiosity\": draw this solution file (spectral radiosity) instead of solving");
  cmd->add_flag("-q,--quiet", args->quiet, "no progress bar or summary");
  cmd->add_option("--resolution", args->resolution, "W H: the image size instead of the scene's camera.resolution")
      ->expected(2)
      ->check(CLI::Range(1, kMaxImageSide));
  cmd->add_option("--max-depth", args->maxDepth, "the ray tree's (or path's) depth instead of the scene's render.max_depth")
      ->check(CLI::Range(0, kMaxRenderDepth));
  cmd->add_option("--elements", args->elements, "render.algorithm \"radiosity\": the element count instead of render.radiosity.elements")
      ->check(CLI::Range(1, 1000000));  // the scene file's limit
  cmd->add_flag("--path-traced", args->pathTraced,
                "render.algorithm \"radiosity\": render the scene with the path tracer instead (compare's path reference)");
  cmd->add_flag("--no-skips", args->noSkips,
                "turn every skip off (shadow-ray culling, fog, the wavelength reductions, transmission, dispersion; spectral info lists them)");
  cmd->add_flag("--print-time", args->printTime,
                "print 'render time: T s (scene load to film)' on stdout (the render alone, without start-up or image writes)");
  cmd->add_option("--ocio", args->ocio, "OpenColorIO config (default: $OCIO, else the shipped config)");
  cmd->add_option("--color-space", args->colorSpace, "working colour space of the EXR (default: the scene's)");
  cmd->add_option("--display", args->display, "OCIO display of the display image");
  cmd->add_option("--view", args->view, "OCIO view of the display image");
  cmd->callback([args] {
    try {
      setExitCode(runRender(*args));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "spectral: error: %s\n", e.what());
      setExitCode(1);
    }
  });
}

}  // namespace spectral::cli
