// Primary-ray throughput of the renderer (camera ray, Embree intersection, local shading with
// shadow rays, film accumulation) for N = 4, 8, 16, against raw Embree rtcIntersect1 on the same
// scene and the same rays. Single-threaded so the ratio compares like with like; one
// multi-threaded full render per N for the absolute figure.
//
//   build/bin/bench_render            (counters: items_per_second = rays/s, vs_embree = ratio to
//                                      raw rtcIntersect1, vs_floor = ratio to raw rtcIntersect1 +
//                                      rtcOccluded1 of the shadow ray)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "bench_util.h"
#include "spectral/render/embree_scene.h"
#include "spectral/render/renderer.h"
#include "tests/support/scene_builder.h"

using namespace spectral;

namespace {

// The example scene (build::sphereOnPlane): a Phong sphere on a diffuse plane (Phong with
// k_s = 0, no k_a), ambient light and a 3200 K point light, 320×240.
const Scene& benchScene() {
  static const Scene s = build::sphereOnPlane(320, 240, 1.0f, PhongModel{}, 0.0f);
  return s;
}

using bench::primaryOptions;
using bench::primaryRays;

// Raw Embree seconds per ray on the bench scene: the best of several timed passes.
double rawSecondsPerRay() {
  static const double v = bench::rawSecondsPerRay(Renderer(benchScene(), primaryOptions(4)), 30);
  return v;
}

// The point light of the bench scene (its second light).
Imath::V3f benchLight() { return std::get<PointLight>(benchScene().lights[1].params).position; }

// The floor: raw rtcIntersect1 and, on a hit, rtcOccluded1 towards the point light, seconds per
// camera ray (best of several passes).
double floorSecondsPerRay() {
  static const double v = bench::bestSecondsPerRay(Renderer(benchScene(), primaryOptions(4)), 30,
                                                   [](RTCScene s, const std::vector<Ray>& rays) {
                                                     return bench::rawEmbreeShadowPass(s, rays, benchLight());
                                                   });
  return v;
}

void BM_EmbreeRawIntersect1(benchmark::State& state) {
  const Renderer r(benchScene(), primaryOptions(4));
  const auto rays = primaryRays(r.camera());
  for (auto _ : state) benchmark::DoNotOptimize(bench::rawEmbreePass(r.geometry().handle(), rays));
  state.SetItemsProcessed(state.iterations() * static_cast<long>(rays.size()));
}
BENCHMARK(BM_EmbreeRawIntersect1)->Unit(benchmark::kMillisecond);

// Raw rtcIntersect1 plus rtcOccluded1 of the shadow ray on every hit: the two queries every
// lit pixel of the renderer makes, with no shading. floor_vs_embree = raw ÷ this: the ratio a
// one-ray-at-a-time renderer could reach if its shading, sampling and film cost nothing.
void BM_EmbreeRawIntersectAndShadow(benchmark::State& state) {
  const Renderer r(benchScene(), primaryOptions(4));
  const auto rays = primaryRays(r.camera());
  for (auto _ : state) benchmark::DoNotOptimize(bench::rawEmbreeShadowPass(r.geometry().handle(), rays, benchLight()));
  state.SetItemsProcessed(state.iterations() * static_cast<long>(rays.size()));
  state.counters["floor_vs_embree"] = rawSecondsPerRay() / floorSecondsPerRay();
}
BENCHMARK(BM_EmbreeRawIntersectAndShadow)->Unit(benchmark::kMillisecond);

// Lane k of a raw Embree packet (RTCRayHit8 or RTCRayHit16) set to the ray, with no hit yet.
template <class Packet>
void setRawLane(Packet& p, int k, const Ray& ray) {
  p.ray.org_x[k] = ray.origin.x;
  p.ray.org_y[k] = ray.origin.y;
  p.ray.org_z[k] = ray.origin.z;
  p.ray.dir_x[k] = ray.dir.x;
  p.ray.dir_y[k] = ray.dir.y;
  p.ray.dir_z[k] = ray.dir.z;
  p.ray.tnear[k] = ray.tmin;
  p.ray.tfar[k] = ray.tmax;
  p.ray.time[k] = 0;
  p.ray.mask[k] = ~0u;
  p.ray.id[k] = 0;
  p.ray.flags[k] = 0;
  p.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
  p.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
}

// Raw rtcIntersect8 over the same rays in 4 × 2 pixel blocks (320 × 240 divides evenly): what a
// packet of coherent camera rays costs per ray, against rtcIntersect1's.
void BM_EmbreeRawIntersect8(benchmark::State& state) {
  const Renderer r(benchScene(), primaryOptions(4));
  const auto rays = primaryRays(r.camera());
  const int w = r.camera().width(), h = r.camera().height();
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  alignas(32) int valid[8];
  for (int& v : valid) v = -1;
  for (auto _ : state) {
    unsigned hits = 0;
    for (int y = 0; y < h; y += 2)
      for (int x = 0; x < w; x += 4) {
        RTCRayHit8 p;
        for (int k = 0; k < 8; ++k) setRawLane(p, k, rays[static_cast<size_t>((y + k / 4) * w + x + k % 4)]);
        rtcIntersect8(valid, r.geometry().handle(), &ctx, &p);
        for (int k = 0; k < 8; ++k) hits += p.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
      }
    benchmark::DoNotOptimize(hits);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(rays.size()));
}
BENCHMARK(BM_EmbreeRawIntersect8)->Unit(benchmark::kMillisecond);

// Raw rtcIntersect8 / rtcIntersect16 over the same rays taken along the rows, W at a time, as
// the renderer's camera packets are (EmbreeScene::intersectPacket, kRayPacket = 16): what one
// packet width costs per ray against the other.
template <int W>
void BM_EmbreeRawRowPacket(benchmark::State& state) {
  static_assert(W == 8 || W == 16);
  using Packet = std::conditional_t<W == 8, RTCRayHit8, RTCRayHit16>;
  const Renderer r(benchScene(), primaryOptions(4));
  const auto rays = primaryRays(r.camera());  // 320 × 240: whole packets
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  alignas(64) int valid[W];
  for (int& v : valid) v = -1;
  for (auto _ : state) {
    unsigned hits = 0;
    for (size_t b = 0; b < rays.size(); b += W) {
      alignas(64) Packet p;
      for (int k = 0; k < W; ++k) setRawLane(p, k, rays[b + static_cast<size_t>(k)]);
      if constexpr (W == 8) rtcIntersect8(valid, r.geometry().handle(), &ctx, &p);
      else rtcIntersect16(valid, r.geometry().handle(), &ctx, &p);
      for (int k = 0; k < W; ++k) hits += p.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
    }
    benchmark::DoNotOptimize(hits);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(rays.size()));
}
BENCHMARK(BM_EmbreeRawRowPacket<8>)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EmbreeRawRowPacket<16>)->Unit(benchmark::kMillisecond);

// Our wrapper: rtcIntersect1 plus the exact hit point and normals.
void BM_EmbreeSceneIntersect(benchmark::State& state) {
  const Renderer r(benchScene(), primaryOptions(4));
  const auto rays = primaryRays(r.camera());
  Hit h;
  for (auto _ : state)
    for (const Ray& ray : rays) benchmark::DoNotOptimize(r.geometry().intersect(ray, h));
  state.SetItemsProcessed(state.iterations() * static_cast<long>(rays.size()));
}
BENCHMARK(BM_EmbreeSceneIntersect)->Unit(benchmark::kMillisecond);

void timeRenderer(benchmark::State& state, const Scene& scene, const RenderOptions& opt) {
  const Renderer r(scene, opt);
  Film film = r.makeFilm();
  const long rays = static_cast<long>(film.width()) * film.height();
  double seconds = 0;
  RayCounters c;
  for (auto _ : state) benchmark::DoNotOptimize(c = bench::renderImage(r, film, seconds));
  state.SetItemsProcessed(state.iterations() * rays);
  // What a frame does: shaded points and shadow rays per camera ray, wavelengths per shaded point.
  state.counters["shaded"] = static_cast<double>(c.shadingPoints) / static_cast<double>(rays);
  state.counters["shadow"] = static_cast<double>(c.shadow) / static_cast<double>(rays);
  state.counters["lambda_per_shade"] = static_cast<double>(c.shadedWavelengths) / static_cast<double>(std::max<std::uint64_t>(c.shadingPoints, 1));
  const double perRay = seconds / (static_cast<double>(state.iterations()) * rays);
  state.counters["vs_embree"] = rawSecondsPerRay() / perRay;  // renderer rays/s ÷ raw Embree rays/s
  state.counters["vs_floor"] = floorSecondsPerRay() / perRay;  // ÷ the two raw queries' rays/s
  state.counters["ns_per_ray"] = perRay * 1e9;
}

// The renderer's own per-pixel loop on one thread: camera ray + intersection + shading (with the
// shadow ray) + film, 1 spp at the pixel centres, hero wavelengths importance-sampled.
void BM_RendererPrimary(benchmark::State& state) {
  timeRenderer(state, benchScene(), primaryOptions(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_RendererPrimary)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);

// The same with every spectrum constant and the even wavelength grid. Such a scene is
// spectrally separable, so the wavelength skip shades it at one wavelength (scene_analysis.h):
// this measures the skip. With the skip off (NoSkip), each sample is shaded at N constant
// wavelengths: what is left is the renderer's structure without transcendental functions or
// spectral tables.
const Scene& flatScene() {
  static const Scene flat = [] {
    Scene s = benchScene();
    s.materials[0].ka = s.materials[0].kd = Spectrum::constant(0.3f);
    s.lights[1].intensity = Spectrum::constant(10.0f);
    return s;
  }();
  return flat;
}
void BM_RendererPrimaryFlatSpectra(benchmark::State& state) {
  RenderOptions o = primaryOptions(static_cast<int>(state.range(0)));
  o.sampling = WavelengthSampling::Even;
  timeRenderer(state, flatScene(), o);
}
BENCHMARK(BM_RendererPrimaryFlatSpectra)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);
void BM_RendererPrimaryFlatSpectraNoSkip(benchmark::State& state) {
  RenderOptions o = primaryOptions(static_cast<int>(state.range(0)));
  o.sampling = WavelengthSampling::Even;
  o.skip.reduceWavelengths = false;
  timeRenderer(state, flatScene(), o);
}
BENCHMARK(BM_RendererPrimaryFlatSpectraNoSkip)->Arg(8)->Unit(benchmark::kMillisecond);

// The whole render() with TBB on all threads, 1 spp: absolute throughput.
void BM_RenderAllThreads(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Renderer r(benchScene(), primaryOptions(n));
  for (auto _ : state) benchmark::DoNotOptimize(r.render().weightSum(0, 0));
  state.SetItemsProcessed(state.iterations() * 320L * 240L);
  state.counters["threads"] = r.stats().threads;
}
BENCHMARK(BM_RenderAllThreads)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
