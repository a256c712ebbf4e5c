// Throughput of the global models and the cost of their skips, on one fixed scene: a glass sphere
// (N-BK7, dispersive, or a constant n = 1.5168), a mirror-like Phong sphere, a diffuse floor, a
// point light and ambient light, 160 × 120 pixels, 1 sample per pixel at the pixel centres, on
// one thread (Renderer::renderRegion), thread CPU time. render.dispersion is "split" (the
// default) unless a benchmark says otherwise.
//
//   build/bin/bench_global_models
//
// Counters:
//   rays_per_second  every ray traced (camera + shadow + reflected/refracted) per second
//   camera_per_second  camera rays (pixels) per second
//   vs_embree        rays_per_second ÷ raw Embree rtcIntersect1 rays per second (camera rays of
//                    the same scene, same thread)
//   vs_skip_on       seconds of this configuration ÷ seconds with every skip on (the same scene)
//   noise_ratio      (BM_DispersionNoise, per render.dispersion mode) standard deviation of a pixel
//                    behind the dispersive glass ÷ behind the constant glass at the same spp;
//                    time_ratio the same for the time; equal_noise_cost = time_ratio ×
//                    noise_ratio²: the work for the same noise
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bench_util.h"
#include "spectral/color/ior_catalog.h"
#include "spectral/render/renderer.h"
#include "tests/support/scene_builder.h"

using namespace spectral;

namespace {

Scene benchScene(GlobalAlgorithm algo, bool dispersive, bool withGlass = true, DispersionMode mode = DispersionMode::Split) {
  Scene s;
  s.path = "bench-global";
  s.camera = build::camera({0, 1.2f, -5}, {0, 0.8f, 0}, 160, 120);
  s.render.algorithm = algo;
  s.render.maxDepth = 5;
  s.render.dispersion = mode;
  Material glass = build::phong(Spectrum::constant(0.0f), Spectrum::constant(algo == GlobalAlgorithm::Hall ? 1.0f : 0.1f), 80,
                                "glass");
  glass.ior = dispersive ? namedIor("N-BK7") : Ior::constant(1.5168);
  glass.hasIor = true;
  glass.optics.setKt(Spectrum::constant(withGlass ? 0.9f : 0.0f));
  glass.optics.absorption = Spectrum::table({360, 830}, {0.05f, 0.2f});
  Material mirror = build::phong(Spectrum::table({360, 500, 700, 830}, {0.1f, 0.5f, 0.2f, 0.3f}), Spectrum::constant(0.5f), 30,
                                 "mirror");
  mirror.ka = mirror.kd;
  mirror.ior = Ior::constant(1.7);
  mirror.hasIor = true;
  Material floor = build::lambert(Spectrum::constant(0.6f), "floor");
  floor.ka = Spectrum::constant(0.6f);
  s.materials = {glass, mirror, floor};
  s.shapes = {build::sphere({-0.9f, 1, 0}, 0.9f, 0), build::sphere({1.0f, 0.8f, 0.6f}, 0.8f, 1), build::plane({0, 0, 0}, {0, 1, 0}, 2)};
  s.lights = {build::ambientLight(Spectrum::constant(0.05f)),
              build::pointLight({2, 4, -3}, Spectrum::blackbody(4000).scaled(1.0f / 200.0f))};
  return s;
}

using bench::primaryOptions;

long totalRays(const RayCounters& c) { return static_cast<long>(c.camera + c.shadow + c.secondary); }

// Seconds for one image on this thread: the best of three.
double imageSeconds(const Scene& s, const RenderOptions& o) {
  const Renderer r(s, o);
  Film film = r.makeFilm();
  double best = 1e30;
  for (int rep = 0; rep < 3; ++rep) {
    double t = 0;
    benchmark::DoNotOptimize(bench::renderImage(r, film, t));
    best = std::min(best, t);
  }
  return best;
}

// Raw rtcIntersect1 seconds per ray over the scene's camera rays (best of 20 passes).
double rawSecondsPerRay() {
  static const double v = bench::rawSecondsPerRay(Renderer(benchScene(GlobalAlgorithm::Whitted, true), primaryOptions(4)), 20);
  return v;
}

void timeConfiguration(benchmark::State& state, const Scene& s, const RenderOptions& o, const Scene* onScene = nullptr,
                       const RenderOptions* onOptions = nullptr) {
  const Renderer r(s, o);
  Film film = r.makeFilm();
  double seconds = 0;
  RayCounters rc;
  for (auto _ : state) rc = bench::renderImage(r, film, seconds);
  const double perImage = seconds / static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations() * totalRays(rc));
  state.counters["rays_per_second"] = static_cast<double>(totalRays(rc)) / perImage;
  state.counters["camera_per_second"] = static_cast<double>(rc.camera) / perImage;
  state.counters["secondary_per_camera"] = static_cast<double>(rc.secondary) / static_cast<double>(rc.camera);
  state.counters["vs_embree"] = rawSecondsPerRay() / (perImage / static_cast<double>(totalRays(rc)));
  if (onScene) state.counters["vs_skip_on"] = perImage / imageSeconds(*onScene, *onOptions);
}

const GlobalAlgorithm kAlgos[] = {GlobalAlgorithm::Local, GlobalAlgorithm::Whitted, GlobalAlgorithm::Hall};

// Each model at N = 4, 8, 16 (range(0): algorithm, range(1): N), dispersive glass.
void BM_GlobalModel(benchmark::State& state) {
  const GlobalAlgorithm algo = kAlgos[state.range(0)];
  state.SetLabel(globalAlgorithmName(algo));
  const Scene s = benchScene(algo, true);
  timeConfiguration(state, s, primaryOptions(static_cast<int>(state.range(1))));
}
BENCHMARK(BM_GlobalModel)->ArgsProduct({{0, 1, 2}, {4, 8, 16}})->Unit(benchmark::kMillisecond);

// The transmission skip: an opaque scene (the glass's k_t = 0) with the skip off (a zero-weight
// refraction ray from every surface) against the skip on.
void BM_SkipTransmissionOff(benchmark::State& state) {
  const GlobalAlgorithm algo = kAlgos[state.range(0)];
  state.SetLabel(globalAlgorithmName(algo));
  const Scene s = benchScene(algo, false, false);
  RenderOptions on = primaryOptions(8), off = on;
  off.skip.transmission = false;
  timeConfiguration(state, s, off, &s, &on);
}
BENCHMARK(BM_SkipTransmissionOff)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// Dispersion: the N-BK7 glass against the constant glass (split: N paths behind the glass;
// Sellmeier per wavelength), and the dispersion skip off on the constant glass (every refraction
// splits into N paths although they all go the same way).
void BM_DispersiveGlass(benchmark::State& state) {
  const GlobalAlgorithm algo = kAlgos[state.range(0)];
  state.SetLabel(globalAlgorithmName(algo));
  const Scene disp = benchScene(algo, true), plain = benchScene(algo, false);
  RenderOptions o = primaryOptions(8);
  o.skip.reduceWavelengths = false;
  timeConfiguration(state, disp, o, &plain, &o);
}
BENCHMARK(BM_DispersiveGlass)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_SkipDispersionOff(benchmark::State& state) {
  const GlobalAlgorithm algo = kAlgos[state.range(0)];
  state.SetLabel(globalAlgorithmName(algo));
  const Scene plain = benchScene(algo, false);
  RenderOptions on = primaryOptions(8), off = on;
  on.skip.reduceWavelengths = off.skip.reduceWavelengths = false;
  off.skip.dispersion = false;
  timeConfiguration(state, plain, off, &plain, &on);
}
BENCHMARK(BM_SkipDispersionOff)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// The price of each dispersion mode: the standard deviation of a pixel over 8 seeds (spp 4,
// random wavelengths, pixel centres) inside the glass sphere's image, N-BK7 ÷ constant-n glass,
// and the time ratio; equal_noise_cost = time ratio × noise ratio² (the work for equal noise).
// range(0): 0 hero, 1 split. Whitted, N = 8.
void BM_DispersionNoise(benchmark::State& state) {
  const DispersionMode mode = state.range(0) == 0 ? DispersionMode::Hero : DispersionMode::Split;
  state.SetLabel(mode == DispersionMode::Hero ? "hero" : "split");
  auto spread = [](const Scene& s) {
    RenderOptions o = primaryOptions(8);
    o.spp = 4;
    o.pixelSampling = PixelSampling::Center;
    o.sampling = WavelengthSampling::Visible;
    o.skip.reduceWavelengths = false;
    o.threads = 1;
    std::vector<std::vector<double>> ys;
    for (int seed = 1; seed <= 8; ++seed) {
      o.seed = static_cast<std::uint64_t>(seed);
      Renderer r(s, o);
      const Film f = r.render();
      std::vector<double> y;
      for (int py = 45; py < 75; ++py)
        for (int px = 30; px < 60; ++px) y.push_back(f.pixelXyz(px, py).y);  // inside the glass
      ys.push_back(y);
    }
    double var = 0;
    const size_t n = ys[0].size();
    for (size_t p = 0; p < n; ++p) {
      double m = 0, m2 = 0;
      for (const auto& y : ys) m += y[p] / 8.0, m2 += y[p] * y[p] / 8.0;
      var += (m2 - m * m) * 8.0 / 7.0 / static_cast<double>(n);
    }
    return std::sqrt(var);
  };
  double ratio = 0, timeRatio = 0;
  for (auto _ : state) {
    const Scene disp = benchScene(GlobalAlgorithm::Whitted, true, true, mode), plain = benchScene(GlobalAlgorithm::Whitted, false);
    ratio = spread(disp) / spread(plain);
    RenderOptions o = primaryOptions(8);
    o.skip.reduceWavelengths = false;
    timeRatio = imageSeconds(disp, o) / imageSeconds(plain, o);
  }
  state.counters["noise_ratio"] = ratio;
  state.counters["time_ratio"] = timeRatio;
  state.counters["equal_noise_cost"] = timeRatio * ratio * ratio;
}
BENCHMARK(BM_DispersionNoise)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
