// The local models on the ray-traced path: rays per second of the local integrator on a fixed
// scene (every local model, point, spot, goniometric and area lights) for N = 4, 8, 16, and the
// cost of each skip of scene_analysis.h, on and off, as a ratio.
//
//   build/bin/bench_local_models
// Counters: items_per_second = rays (camera + shadow) per second on one thread;
// BM_Skip*: off_over_on = time with the skip off ÷ time with it on (> 1: the skip saves time),
// rays_on / rays_off = shadow rays traced each way.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "bench_util.h"
#include "spectral/render/renderer.h"
#include "tests/support/scene_builder.h"

using namespace spectral;

namespace {

using bench::primaryOptions;
using bench::renderImage;

Material mat(const char* name, LocalModel m, Spectrum kd, Spectrum ks, float e) {
  Material x = build::material(name, std::move(m), kd, ks, e);
  x.ka = kd;
  return x;
}

// Five spheres, one per local model, on a Lambert floor; ambient, point, spot, goniometric
// (inline table) and a 16-sample area light. 160 × 120.
const Scene& fixedScene() {
  static const Scene s = [] {
    Scene sc;
    sc.camera = build::camera({0, 2, -7}, {0, 0.8f, 0}, 160, 120, 45);
    const Spectrum red = Spectrum::table({400, 550, 700}, {0.1f, 0.2f, 0.7f});
    const Spectrum none = Spectrum::constant(0);
    sc.materials.push_back(mat("floor", LambertModel{}, Spectrum::constant(0.7f), none, 1));
    sc.materials.push_back(mat("lambert", LambertModel{}, red, none, 1));
    sc.materials.push_back(mat("phong", PhongModel{}, red, Spectrum::constant(0.4f), 60));
    sc.materials.push_back(mat("blinn-phong", BlinnPhongModel{}, red, Spectrum::constant(0.4f), 60));
    Material gold = mat("blinn", BlinnModel{MicrofacetDistribution::Beckmann, 0.2f}, Spectrum::constant(0.05f),
                        Spectrum::constant(1.0f), 1);
    gold.ior = Ior::conductor({400, 500, 600, 700}, {1.47f, 0.97f, 0.25f, 0.16f}, {1.95f, 1.87f, 2.98f, 3.95f});
    gold.hasIor = true;
    sc.materials.push_back(gold);
    sc.materials.push_back(mat("opengl", OpenGLModel{}, red, Spectrum::constant(0.5f), 32));
    sc.shapes.push_back(build::plane({0, 0, 0}, {0, 1, 0}, 0));
    for (int i = 0; i < 5; ++i)
      sc.shapes.push_back(build::sphere({-3.0f + 1.5f * static_cast<float>(i), 0.6f, 0.0f}, 0.6f, 1 + i));
    const auto table = std::make_shared<const GoniometricTable>(
        makeTypeCTable({0, 30, 60, 90}, {0, 90, 180}, {100, 80, 40, 5, 100, 60, 20, 2, 100, 90, 60, 10}, 1.0, "bench"));
    sc.lights = {build::ambientLight(Spectrum::constant(0.05f)),
                 build::pointLight({3, 5, -4}, Spectrum::blackbody(3200).scaled(2e-4f)),
                 build::spotLight({-2, 4, -1}, Imath::V3f(0.3f, -1, 0.2f).normalized(), 30, 4, Spectrum::constant(1.5f)),
                 build::goniometricLight({0, 4, 1}, {0, -1, 0}, {1, 0, 0}, table, Spectrum::constant(0.01f)),
                 // edge1 × edge2 = x × z = −y: it emits downwards
                 build::quadAreaLight({-1, 5, -1}, {2, 0, 0}, {0, 0, 2}, Spectrum::constant(2.0f), 16)};
    return sc;
  }();
  return s;
}

void BM_LocalModelsFixedScene(benchmark::State& state) {
  const Renderer r(fixedScene(), primaryOptions(static_cast<int>(state.range(0))));
  Film film = r.makeFilm();
  double seconds = 0;
  std::uint64_t rays = 0;
  for (auto _ : state) {
    const RayCounters c = renderImage(r, film, seconds);
    rays += c.camera + c.shadow;
    state.SetIterationTime(seconds);
    seconds = 0;
  }
  state.SetItemsProcessed(static_cast<int64_t>(rays));
}
BENCHMARK(BM_LocalModelsFixedScene)->Arg(4)->Arg(8)->Arg(16)->UseManualTime()->Unit(benchmark::kMillisecond);

// One skip on and off on the same scene: each iteration renders both ways.
void timeSkip(benchmark::State& state, const Scene& scene, int n, void (*turnOff)(SkipOptions&)) {
  RenderOptions on = primaryOptions(n), off = primaryOptions(n);
  turnOff(off.skip);
  const Renderer ron(scene, on), roff(scene, off);
  Film fon = ron.makeFilm(), foff = roff.makeFilm();
  double ton = 0, toff = 0;
  RayCounters con, coff;
  for (auto _ : state) {
    double t = 0;
    con = renderImage(ron, fon, t);
    ton += t;
    state.SetIterationTime(t);
    coff = renderImage(roff, foff, toff);
  }
  state.counters["off_over_on"] = toff / ton;
  state.counters["rays_on"] = static_cast<double>(con.shadow);
  state.counters["rays_off"] = static_cast<double>(coff.shadow);
}

// Light culling: the fixed scene (spot cone, goniometric range, lights behind surfaces, area
// light below tangent planes).
void BM_SkipLightCulling(benchmark::State& state) {
  timeSkip(state, fixedScene(), 8, [](SkipOptions& s) { s.cullLights = false; });
}
BENCHMARK(BM_SkipLightCulling)->UseManualTime()->Unit(benchmark::kMillisecond);

// The cut-off: the fixed scene plus eight faint distant lights (1/r² at ~40 units), cut at 1e-3.
void BM_SkipLightCutoff(benchmark::State& state) {
  static const Scene s = [] {
    Scene sc = fixedScene();
    for (int i = 0; i < 8; ++i) {
      const float a = 0.8f * static_cast<float>(i);
      sc.lights.push_back(build::pointLight({40.0f * std::cos(a), 6.0f, 40.0f * std::sin(a)}, Spectrum::constant(1.0f), {1, 0, 0}));
    }
    sc.render.lightCutoff = 1e-3f;
    return sc;
  }();
  timeSkip(state, s, 8, [](SkipOptions& k) { k.cullLights = false; });
}
BENCHMARK(BM_SkipLightCutoff)->UseManualTime()->Unit(benchmark::kMillisecond);

// Fog that changes nothing (k_min = k_max = 1).
void BM_SkipFog(benchmark::State& state) {
  static const Scene s = [] {
    Scene sc = fixedScene();
    Fog f;
    f.color = Spectrum::blackbody(6500);
    f.nearDistance = 1;
    f.farDistance = 20;
    f.kMin = f.kMax = 1.0f;
    sc.fog = f;
    return sc;
  }();
  timeSkip(state, s, 8, [](SkipOptions& k) { k.fog = false; });
}
BENCHMARK(BM_SkipFog)->UseManualTime()->Unit(benchmark::kMillisecond);

// One wavelength for a separable scene: grey materials, every light a multiple of one
// blackbody; N = 4, 8, 16.
void BM_SkipWavelengths(benchmark::State& state) {
  static const Scene s = [] {
    Scene sc = fixedScene();
    for (Material& m : sc.materials) {
      m.ka = m.kd = Spectrum::constant(0.5f);
      if (std::holds_alternative<BlinnModel>(m.model)) m.ior = Ior::conductor(0.3, 3.0);
    }
    const Spectrum bb = Spectrum::blackbody(4000);
    const float scales[] = {2e-5f, 2e-4f, 2e-4f, 2e-6f, 3e-4f};
    for (size_t i = 0; i < sc.lights.size(); ++i) sc.lights[i].intensity = bb.scaled(scales[i]);
    return sc;
  }();
  timeSkip(state, s, static_cast<int>(state.range(0)), [](SkipOptions& k) { k.reduceWavelengths = false; });
}
BENCHMARK(BM_SkipWavelengths)->Arg(4)->Arg(8)->Arg(16)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
