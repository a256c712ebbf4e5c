// How run time grows with the image, the geometry and the threads (issue 12's scaling targets):
//  - BM_Pixels: one thread, 1 spp, N = 8, the sphere on a plane of scene_builder.h from 80×60 to
//    640×480: ns_per_pixel stays flat when time is linear in pixels;
//  - BM_Triangles: the same camera over a rippled height-field mesh of 2·10³ … 2·10⁷ triangles
//    in place of the plane: ns_per_ray (one thread, 320×240 primary rays with shading and shadow
//    rays) grows ~ log T with the BVH's depth; build_s and bytes_per_triangle (the growth of the
//    process's resident memory over the renderer's construction, per triangle: our copy of the
//    mesh and Embree's BVH) are reported beside it, and raw_ns_per_ray: Embree's two queries of
//    each camera ray alone (rtcIntersect1, rtcOccluded1 of the shadow ray), one ray at a time;
//  - BM_Threads: the whole render() (TBB) on 1 and 2 threads, wall time: the speed-up is the
//    ratio of the two rows of one run.
//
//   build/bin/bench_scaling [--benchmark_filter=BM_Triangles]
#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <string>
#include <unistd.h>

#include "bench_util.h"
#include "spectral/core/elapsed.h"
#include "tests/support/scene_builder.h"

using namespace spectral;

namespace {

// Resident set size of this process, bytes (/proc/self/statm's second field × the page size).
double residentBytes() {
  std::ifstream in("/proc/self/statm");
  double pages = 0, resident = 0;
  in >> pages >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

// The renderer's single-thread image loop, timed per iteration; returns ns per pixel (1 spp:
// per camera ray) and counts the pixels as the benchmark's items.
double timePixels(benchmark::State& state, const Renderer& r) {
  Film film = r.makeFilm();
  double seconds = 0;
  for (auto _ : state) benchmark::DoNotOptimize(bench::renderImage(r, film, seconds));
  const double pixels = static_cast<double>(film.width()) * film.height();
  state.SetItemsProcessed(state.iterations() * static_cast<long>(pixels));
  return 1e9 * seconds / (static_cast<double>(state.iterations()) * pixels);
}

void BM_Pixels(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  const Scene s = build::sphereOnPlane(80 * k, 60 * k, 1.0f, PhongModel{}, 0.0f);
  const Renderer r(s, bench::primaryOptions(8));
  state.counters["ns_per_pixel"] = timePixels(state, r);
  state.counters["pixels"] = static_cast<double>(s.camera.width) * s.camera.height;
}
BENCHMARK(BM_Pixels)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);

// A height field y = 0.05·sin(3x)·cos(3z) over [−6, 6]² of n × n cells, two triangles each.
Shape rippledGround(int n, int material) {
  Shape m;
  m.type = m.sourceType = ShapeType::Mesh;
  m.material = material;
  m.name = "ground";
  m.positions.reserve(static_cast<size_t>(n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const float x = -6.0f + 12.0f * static_cast<float>(i) / static_cast<float>(n);
      const float z = -6.0f + 12.0f * static_cast<float>(j) / static_cast<float>(n);
      m.positions.push_back({x, 0.05f * std::sin(3.0f * x) * std::cos(3.0f * z), z});
    }
  m.triangles.reserve(2 * static_cast<size_t>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.triangles.push_back({a, c, b});  // counter-clockwise seen from above (+y)
      m.triangles.push_back({b, c, d});
    }
  return m;
}

void BM_Triangles(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));  // cells per side: 2·n² triangles
  Scene s = build::sphereOnPlane(320, 240, 1.0f, PhongModel{}, 0.0f);
  s.shapes[1] = rippledGround(n, 1);
  const double triangles = 2.0 * n * n;
  const double before = residentBytes();
  const auto t0 = std::chrono::steady_clock::now();
  const Renderer r(s, bench::primaryOptions(8));
  const double build = secondsSince(t0);
  const double grown = residentBytes() - before;
  state.counters["ns_per_ray"] = timePixels(state, r);
  // Embree's part: raw rtcIntersect1 of the camera rays and rtcOccluded1 of each hit's shadow
  // ray to the point light, one at a time (bench_util.h; best of three passes). The renderer
  // traces them in packets, but what grows with the mesh is this traversal.
  const Imath::V3f light = std::get<PointLight>(s.lights[1].params).position;
  state.counters["raw_ns_per_ray"] =
      1e9 * bench::bestSecondsPerRay(r, 3, [&](RTCScene g, const std::vector<Ray>& rays) { return bench::rawEmbreeShadowPass(g, rays, light); });
  state.counters["triangles"] = triangles;
  state.counters["build_s"] = build;
  state.counters["bytes_per_triangle"] = grown / triangles;
}
BENCHMARK(BM_Triangles)->Arg(32)->Arg(100)->Arg(316)->Arg(1000)->Arg(3162)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Threads(benchmark::State& state) {
  const Scene s = build::sphereOnPlane(320, 240, 1.0f, PhongModel{}, 0.0f);
  RenderOptions o = bench::primaryOptions(8);
  o.spp = 16;
  o.pixelSampling = PixelSampling::Jitter;
  o.threads = static_cast<int>(state.range(0));
  Renderer r(s, o);
  for (auto _ : state) benchmark::DoNotOptimize(r.render().weightSum(0, 0));
  state.SetItemsProcessed(state.iterations() * 320L * 240L * 16L);
  state.counters["threads"] = r.stats().threads;
}
BENCHMARK(BM_Threads)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
