// The local algorithm for scenes with transmitting materials (k_t ≠ 0): each hit is shaded with
// its material's local model (local_integrator.h), plus for a transmitting surface the specular
// transmission highlight of every light beyond it (spectral/models/README.md, "Transmission highlight"):
//   L_tspek,j = k_t(λ)·cos^p(φ_j)·I_Lq,j,  cos φ_j = T(λ)·V_j,
// T the refracted viewing direction at each wavelength (n(λ) on both sides, no highlight on total
// reflection), V_j = L_j the direction towards the light on the far side (its shadow ray leaves
// from there), times the light's factor f(r_j). No ray is refracted: the local algorithm has no
// secondary rays, except that a material with a transparency mode blends in what lies straight
// behind it (transparency without refraction, models/transparency.h).
#pragma once
#include "local_integrator.h"
#include "recursive_tracer.h"

namespace spectral {

template <int N>
class LocalTransparencyIntegrator : public RecursiveTracer<N> {
 public:
  LocalTransparencyIntegrator(const Scene& scene, const EmbreeScene& geometry, const SkipOptions& skip = {})
      : RecursiveTracer<N>(scene, geometry, skip), local_(scene, geometry, skip) {}

 protected:
  SampledSpectrum<N> shadeHit(const Ray& ray, const Hit& hit, const typename RecursiveTracer<N>::Branch& b,
                              Sampler& sampler, RayCounters& counters) const override;

 private:
  LocalIntegrator<N> local_;
};

SPECTRAL_DECLARE_SHADING(LocalTransparencyIntegrator)

}  // namespace spectral
