// A Lambert plane (k_d = 1 at every wavelength) for light tests, and its radiance at a point.
#pragma once
#include <gtest/gtest.h>

#include "spectral/render/embree_scene.h"
#include "spectral/render/local_integrator.h"
#include "spectral/scene/scene.h"

namespace spectral::test {

inline Scene litPlane() {
  Scene s;
  Material m;
  m.name = "white";
  m.model = LocalModel::Lambert;
  m.kd = Spectrum::constant(1.0f);
  s.materials = {m};
  Shape pl;
  pl.type = ShapeType::Plane;
  pl.point = {0, 0, 0};
  pl.normal = {0, 1, 0};
  pl.material = 0;
  s.shapes = {pl};
  return s;
}

// The mean over `jitters` sampler draws of the radiance (first wavelength) leaving the plane at P
// towards a viewer just above it.
inline double meanRadianceAt(const Scene& s, const Imath::V3f& P, int jitters, RayCounters* rc = nullptr) {
  const EmbreeScene geo(s);
  const LocalIntegrator<4> integ(s, geo);
  Ray r;
  r.origin = P + Imath::V3f(0.01f, 0.01f, 0.0f);
  r.dir = (P - r.origin).normalized();
  const auto w = SampledWavelengths<4>::sampleUniform(0.5f);
  double sum = 0.0;
  RayCounters local;
  for (int j = 0; j < jitters; ++j) {
    Sampler smp(3, 1, 2, static_cast<std::uint32_t>(j));
    sum += integ.Li(r, w, smp, rc ? *rc : local)[0];
  }
  return sum / jitters;
}

}  // namespace spectral::test
