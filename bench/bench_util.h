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

// One pass of raw rtcIntersect1 over the rays; returns the hit count (to be kept alive).
inline unsigned rawEmbreePass(RTCScene scene, const std::vector<Ray>& rays) {
  unsigned hits = 0;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  for (const Ray& r : rays) {
    RTCRayHit rh;
    rh.ray.org_x = r.origin.x;
    rh.ray.org_y = r.origin.y;
    rh.ray.org_z = r.origin.z;
    rh.ray.tnear = r.tmin;
    rh.ray.dir_x = r.dir.x;
    rh.ray.dir_y = r.dir.y;
    rh.ray.dir_z = r.dir.z;
    rh.ray.time = 0;
    rh.ray.tfar = r.tmax;
    rh.ray.mask = ~0u;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &ctx, &rh);
    hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
  }
  return hits;
}

// Raw Embree seconds per camera ray of the renderer's scene: the best of `passes` timed passes.
inline double rawSecondsPerRay(const Renderer& r, int passes) {
  const auto rays = primaryRays(r.camera());
  double best = 1e30;
  for (int rep = 0; rep < passes; ++rep) {
    const double t0 = threadSeconds();
    unsigned hits = rawEmbreePass(r.geometry().handle(), rays);
    benchmark::DoNotOptimize(hits);
    best = std::min(best, threadSeconds() - t0);
  }
  return best / static_cast<double>(rays.size());
}

}  // namespace spectral::bench
