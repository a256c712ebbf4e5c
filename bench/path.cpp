// The path tracer's time to a given standard error on the measured Cornell box
// (refscenes/cornell_path.json: its resolution, 8 wavelengths, max_depth 12), on one thread
// (render threads = 1), wall time of Renderer::render() (the machine may be shared: run it
// alone for figures).
//
//   build/bin/bench_path
//
// Counters (per spp of the run):
//   rel_stderr       the mean relative standard error of the image, Σσ_Y/ΣY (path_pixel_error.h)
//   seconds_per_spp  render time ÷ spp
//   s_to_1pct, s_to_0p1pct  the time to a mean relative standard error of 1 % and 0.1 %,
//                    extrapolated by the 1/√spp law from this run: time × (rel_stderr/target)²
//                    (that the law holds shows as equal figures across the spp of the runs)
//   rays_per_second  camera + shadow + bounce rays per second
#include <benchmark/benchmark.h>

#include <string>

#include "spectral/render/path_pixel_error.h"
#include "spectral/render/renderer.h"
#include "spectral/scene/scene_loader.h"

using namespace spectral;

namespace {

const Scene& cornell() {
  static const Scene s = loadScene(std::string(SPECTRAL_SOURCE_DIR) + "/refscenes/cornell_path.json");
  return s;
}

void BM_PathCornellTimeToError(benchmark::State& state) {
  const Scene& scene = cornell();
  RenderOptions o = RenderOptions::fromScene(scene.render);
  o.spp = static_cast<int>(state.range(0));
  o.threads = 1;
  o.progress = false;
  o.pixelErrors = true;
  double seconds = 0.0, rel = 0.0, rays = 0.0;
  int runs = 0;
  for (auto _ : state) {
    Renderer r(scene, o);
    Film f = r.render();
    benchmark::DoNotOptimize(f);
    state.SetIterationTime(r.stats().seconds);
    seconds += r.stats().seconds;
    rel += PixelErrorFilm(f).meanRelativeError();
    const RayCounters& c = r.stats().rays;
    rays += static_cast<double>(c.camera + c.shadow + c.secondary);
    ++runs;
  }
  const double t = seconds / runs, e = rel / runs;
  state.counters["rel_stderr"] = e;
  state.counters["seconds_per_spp"] = t / o.spp;
  state.counters["s_to_1pct"] = t * (e / 0.01) * (e / 0.01);
  state.counters["s_to_0p1pct"] = t * (e / 0.001) * (e / 0.001);
  state.counters["rays_per_second"] = rays / seconds;
}
BENCHMARK(BM_PathCornellTimeToError)->Arg(16)->Arg(64)->UseManualTime()->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
