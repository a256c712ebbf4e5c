// The radiance at a point of a lit plane (build::planeFromAbove, tests/support/scene_builder.h).
#pragma once
#include <gtest/gtest.h>

#include "spectral/render/embree_scene.h"
#include "spectral/render/local_integrator.h"
#include "spectral/scene/scene.h"
#include "tests/support/scene_builder.h"

namespace spectral::test {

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
