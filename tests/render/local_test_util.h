// The local-model render tests look at build::planeFromAbove (tests/support/scene_builder.h)
// through one pixel at a time.
#pragma once
#include <cmath>

#include "spectral/render/camera.h"
#include "spectral/render/embree_scene.h"
#include "spectral/render/local_integrator.h"
#include "spectral/scene/scene.h"
#include "tests/support/scene_builder.h"

namespace spectral::test {

// The radiance the local integrator returns through the centre of pixel (x, y), and the hit.
template <int N>
SampledSpectrum<N> pixelRadiance(const Scene& s, const EmbreeScene& geo, const LocalIntegrator<N>& integ, int x, int y,
                                 const SampledWavelengths<N>& w, Hit* hitOut = nullptr, RayCounters* rc = nullptr,
                                 std::uint32_t sample = 0) {
  const PinholeCamera cam(s.camera);
  const Ray ray = cam.generateRay(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
  Hit hit;
  if (hitOut) {
    hitOut->shape = -1;
    if (geo.intersect(ray, hit)) *hitOut = hit;
  }
  Sampler smp(7, static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), sample);
  RayCounters local;
  return integ.Li(ray, w, smp, rc ? *rc : local);
}

}  // namespace spectral::test
