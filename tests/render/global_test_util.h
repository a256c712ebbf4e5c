// The global models' tests: a base scene (the shapes and materials come from
// tests/support/scene_builder.h), direct calls of an integrator along a given ray, and the
// Fresnel reflectance the references use.
#pragma once
#include <Imath/ImathVec.h>

#include <algorithm>
#include <cmath>

#include "spectral/render/embree_scene.h"
#include "spectral/render/global_integrators.h"
#include "spectral/render/hall_integrator.h"
#include "spectral/render/whitted_integrator.h"
#include "spectral/scene/scene.h"
#include "tests/support/scene_builder.h"

namespace gt {

using spectral::Vec3;

// A w × h camera at (0, 0, −5) looking at the origin, and threshold 0.
inline spectral::Scene baseScene(int w = 16, int h = 12) {
  spectral::Scene s;
  s.path = "global-test";
  s.camera = spectral::build::camera({0, 0, -5}, {0, 0, 0}, w, h);
  s.render.threshold = 0.0f;  // every branch of non-zero weight, for comparisons with closed forms
  return s;
}

inline spectral::Ray ray(Vec3 o, Vec3 d) {
  spectral::Ray r;
  r.origin = o;
  r.dir = d.normalized();
  return r;
}

// Unpolarised Fresnel reflectance of light arriving from index n1 at n2, |cos θ_i| = |cosI|,
// written out in double for the references (Born & Wolf §1.5.2); 1 beyond the critical angle.
inline double fresnel(double cosI, double n1, double n2) {
  cosI = std::min(std::fabs(cosI), 1.0);
  const double s2 = (n1 / n2) * (n1 / n2) * (1 - cosI * cosI);
  if (s2 >= 1) return 1;
  const double cosT = std::sqrt(1 - s2);
  const double rs = (n1 * cosI - n2 * cosT) / (n1 * cosI + n2 * cosT);
  const double rp = (n2 * cosI - n1 * cosT) / (n2 * cosI + n1 * cosT);
  return 0.5 * (rs * rs + rp * rp);
}

// Li of one ray with a fresh sampler.
template <int N>
spectral::SampledSpectrum<N> li(const spectral::Integrator<N>& integ, const spectral::Ray& r,
                                const spectral::SampledWavelengths<N>& w, spectral::RayCounters* counters = nullptr) {
  spectral::Sampler smp(1, 0, 0, 0);
  spectral::RayCounters c;
  const auto L = integ.Li(r, w, smp, c);
  if (counters) *counters += c;
  return L;
}

// Li of one ray through the scene, with its own EmbreeScene and integrator I<N> (Whitted, Hall).
template <template <int> class I, int N>
spectral::SampledSpectrum<N> traceOnce(const spectral::Scene& s, const spectral::Ray& r, const spectral::SampledWavelengths<N>& w,
                                       spectral::RayCounters* counters = nullptr) {
  const spectral::EmbreeScene geo(s);
  const I<N> integ(s, geo);
  return li<N>(integ, r, w, counters);
}

}  // namespace gt
