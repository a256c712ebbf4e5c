// Scenes for the local-model render tests: a plane y = 0 seen from above, lights chosen per test.
#pragma once
#include <cmath>

#include "spectral/render/camera.h"
#include "spectral/render/embree_scene.h"
#include "spectral/render/local_integrator.h"
#include "spectral/scene/scene.h"

namespace spectral::test {

// A w × h camera at (0, height, 0) looking straight down at the plane y = 0 (up = +z), a
// Lambert material with k_d (index 0) on the plane.
inline Scene planeFromAbove(const Spectrum& kd, int w = 16, int h = 16, float height = 4.0f, float fov = 60.0f) {
  Scene s;
  s.camera.position = {0, height, 0};
  s.camera.lookAt = {0, 0, 0};
  s.camera.up = {0, 0, 1};
  s.camera.fovDeg = fov;
  s.camera.width = w;
  s.camera.height = h;
  Material m;
  m.name = "plane";
  m.model = LocalModel::Lambert;
  m.kd = kd;
  s.materials = {m};
  Shape pl;
  pl.type = ShapeType::Plane;
  pl.point = {0, 0, 0};
  pl.normal = {0, 1, 0};
  pl.material = 0;
  pl.name = "plane";
  s.shapes = {pl};
  return s;
}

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
