// Direct lighting with the local models (spectral/models/README.md, "Local models"): at the first hit,
//   L = L_e + k_a·E_a + Σ_j Σ_samples V·factor·{L_diffus,j + L_rspek,j}  (+ OpenGL's C_La,j),
// E_a the sum of the ambient lights, V ∈ {0, 1} the shadow ray's verdict (a point in shadow
// keeps its ambient and emitted light), factor the light sample's f(r)·s (light_sources.h).
// Then fog (fog.h) by the distance to the hit. Every formula comes from spectral/models; the
// light loop and its skips are direct_lighting.h.
#pragma once
#include <vector>

#include "../scene/scene.h"
#include "direct_lighting.h"
#include "embree_scene.h"
#include "integrator.h"
#include "skip_options.h"

namespace spectral {

template <int N>
class LocalIntegrator : public Integrator<N> {
 public:
  // Scene and geometry must outlive the integrator.
  LocalIntegrator(const Scene& scene, const EmbreeScene& geometry, const SkipOptions& skip = {});

  SampledSpectrum<N> Li(const Ray& ray, const SampledWavelengths<N>& w, Sampler& sampler,
                        RayCounters& counters) const override;

  // Shading of a known hit seen along ray, without fog (for tests and for integrators that
  // extend this one). The sampler jitters area-light samples.
  SampledSpectrum<N> shade(const Ray& ray, const Hit& hit, const SampledWavelengths<N>& w, Sampler& sampler,
                           RayCounters& counters) const;
  // The same with a sampler of its own (fixed seed): for callers without area lights.
  SampledSpectrum<N> shade(const Ray& ray, const Hit& hit, const SampledWavelengths<N>& w,
                           RayCounters& counters) const;

  // Fog over a distance l from the viewer (+∞ for a ray that hit nothing); L unchanged when the
  // scene has no fog or (with the fog skip) one that changes nothing.
  SampledSpectrum<N> fog(const SampledSpectrum<N>& L, float l, const SampledWavelengths<N>& w,
                         RayCounters& counters) const;

  const LightSet& lights() const { return lights_; }

 private:
  const Scene& scene_;
  const EmbreeScene& geometry_;
  SkipOptions skip_;
  LightSet lights_;
  bool fogActive_ = false;
};

extern template class LocalIntegrator<1>;
extern template class LocalIntegrator<4>;
extern template class LocalIntegrator<8>;
extern template class LocalIntegrator<16>;

}  // namespace spectral
