// Direct lighting with the local models (spectral/models/README.md, "Local models"): at the first hit,
//   L = L_e + k_a·E_a + Σ_j Σ_samples V·factor·{L_diffus,j + L_rspek,j}  (+ OpenGL's C_La,j),
// E_a the sum of the ambient lights, V ∈ {0, 1} the shadow ray's verdict (a point in shadow
// keeps its ambient and emitted light), factor the light sample's f(r)·s (light_sources.h).
// Then fog (fog.h) by the distance to the hit. Every formula comes from spectral/models; the
// light loop and its skips are direct_lighting.h.
#pragma once
#include <vector>

#include "../core/wavelength_counts.h"
#include "scene_integrator.h"

namespace spectral {

template <int N>
class LocalIntegrator : public SceneIntegrator<N> {
 public:
  // Scene and geometry must outlive the integrator.
  LocalIntegrator(const Scene& scene, const EmbreeScene& geometry, const SkipOptions& skip = {});

  SampledSpectrum<N> Li(const Ray& ray, const SampledWavelengths<N>& w, Sampler& sampler,
                        RayCounters& counters) const override;
  SampledSpectrum<N> LiFrom(const Ray& ray, const Hit* first, const SampledWavelengths<N>& w, Sampler& sampler,
                            RayCounters& counters) const override;
  // The packet's shadow rays traced together, kRayPacket at a time (direct_lighting.h's ShadowPacket).
  void LiFromPacket(const PacketSample<N>* samples, int count, SampledSpectrum<N>* out,
                    RayCounters& counters) const override;
  bool startsFromHit() const override { return true; }
  bool missIsBlack() const override { return !this->hasFog(); }  // LiFrom: fogged(0)

  // Shading of a known hit seen along ray, without fog (for tests and for integrators that
  // extend this one). The sampler jitters area-light samples.
  SampledSpectrum<N> shade(const Ray& ray, const Hit& hit, const SampledWavelengths<N>& w, Sampler& sampler,
                           RayCounters& counters) const;
  // The same with a sampler of its own (fixed seed): for callers without area lights.
  SampledSpectrum<N> shade(const Ray& ray, const Hit& hit, const SampledWavelengths<N>& w,
                           RayCounters& counters) const;


 private:
  // L with the fog of the camera ray's length to its hit (none: infinite).
  SampledSpectrum<N> fogged(const Ray& ray, const Hit* hit, const SampledSpectrum<N>& L, const SampledWavelengths<N>& w,
                            RayCounters& counters) const;
  template <class Visibility>
  SampledSpectrum<N> shadeWith(const Ray& ray, const Hit& hit, const SampledWavelengths<N>& w, Sampler& sampler,
                               RayCounters& counters, const Visibility& visible) const;
  using SceneIntegrator<N>::scene_;
  using SceneIntegrator<N>::geometry_;
  using SceneIntegrator<N>::skip_;
  using SceneIntegrator<N>::lights_;
};

SPECTRAL_DECLARE_SHADING(LocalIntegrator)

}  // namespace spectral
