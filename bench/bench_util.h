// What the benchmark programs share: thread CPU time, a timed single-thread render, the options of a 1-spp render at the pixel
// centres, the camera rays of an image and one pass of raw Embree rtcIntersect1 over them (the
// yardstick the renderer's rays are compared with). Their scenes come from
// tests/support/scene_builder.h.
#pragma once
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <algorithm>
#include <ctime>
#include <vector>

#include "spectral/render/camera.h"
#include "spectral/render/embree_scene.h"
#include "spectral/render/renderer.h"

namespace spectral::bench {

// CPU time of the calling thread: the machine may be shared, and both sides run on one thread.
inline double threadSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// One single-thread render of the whole image into `film`; adds its thread time to `seconds`.
inline RayCounters renderImage(const Renderer& r, Film& film, double& seconds) {
  const double t0 = threadSeconds();
  const RayCounters c = r.renderRegion(film, 0, 0, film.width(), film.height());
  seconds += threadSeconds() - t0;
  return c;
}

// N wavelengths, 1 sample per pixel at the pixel centres, no progress bar.
inline RenderOptions primaryOptions(int n) {
  RenderOptions o;
  o.wavelengths = n;
  o.spp = 1;
  o.pixelSampling = PixelSampling::Center;
  o.progress = false;
  return o;
}

// The camera's rays at the pixel centres: exactly the rays renderRegion traces at 1 spp.
inline std::vector<Ray> primaryRays(const PinholeCamera& cam) {
  std::vector<Ray> rays;
  for (int y = 0; y < cam.height(); ++y)
    for (int x = 0; x < cam.width(); ++x) rays.push_back(cam.generateRay(x + 0.5f, y + 0.5f));
  return rays;
}

// Embree's ray for origin o, direction d over [tnear, tfar].
inline RTCRay embreeRay(const Imath::V3f& o, const Imath::V3f& d, float tnear, float tfar) {
  RTCRay r;
  r.org_x = o.x;
  r.org_y = o.y;
  r.org_z = o.z;
  r.tnear = tnear;
  r.dir_x = d.x;
  r.dir_y = d.y;
  r.dir_z = d.z;
  r.time = 0;
  r.tfar = tfar;
  r.mask = ~0u;
  r.id = 0;
  r.flags = 0;
  return r;
}

// Raw rtcIntersect1 of r: true on a hit, its distance in *t.
inline bool rawClosestHit(RTCScene scene, RTCIntersectContext& ctx, const Ray& r, float* t) {
  RTCRayHit rh;
  rh.ray = embreeRay(r.origin, r.dir, r.tmin, r.tmax);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &ctx, &rh);
  *t = rh.ray.tfar;
  return rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
}

// One pass of raw rtcIntersect1 over the rays; returns the hit count (to be kept alive).
inline unsigned rawEmbreePass(RTCScene scene, const std::vector<Ray>& rays) {
  unsigned hits = 0;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  float t;
  for (const Ray& r : rays) hits += rawClosestHit(scene, ctx, r, &t);
  return hits;
}

// The two Embree queries a lit pixel needs and nothing else: rtcIntersect1 of the camera ray and,
// on a hit, rtcOccluded1 of the shadow ray from the hit point to a point light at `light`.
// Returns the count of lit hits (to be kept alive). The floor of any renderer that shades
// with shadows one ray at a time: its ratio to rawEmbreePass bounds the renderer's.
inline unsigned rawEmbreeShadowPass(RTCScene scene, const std::vector<Ray>& rays, const Imath::V3f& light) {
  unsigned lit = 0;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  for (const Ray& r : rays) {
    float t;
    if (!rawClosestHit(scene, ctx, r, &t)) continue;
    const Imath::V3f p = r.origin + r.dir * t;
    // Unnormalised towards the light, which sits at t = 1.
    RTCRay s = embreeRay(p, light - p, 1e-4f, 1.0f - 1e-4f);
    rtcOccluded1(scene, &ctx, &s);
    lit += s.tfar >= 0.0f;  // Embree sets tfar to -inf when occluded
  }
  return lit;
}

// Seconds per camera ray of a pass over the renderer's camera rays: the best of `passes`.
template <class Pass>
double bestSecondsPerRay(const Renderer& r, int passes, Pass pass) {
  const auto rays = primaryRays(r.camera());
  double best = 1e30;
  for (int rep = 0; rep < passes; ++rep) {
    const double t0 = threadSeconds();
    unsigned n = pass(r.geometry().handle(), rays);
    benchmark::DoNotOptimize(n);
    best = std::min(best, threadSeconds() - t0);
  }
  return best / static_cast<double>(rays.size());
}

// Raw Embree seconds per camera ray of the renderer's scene: the best of `passes` timed passes.
inline double rawSecondsPerRay(const Renderer& r, int passes) {
  return bestSecondsPerRay(r, passes, [](RTCScene s, const std::vector<Ray>& rays) { return rawEmbreePass(s, rays); });
}

}  // namespace spectral::bench
