// Whitted's global model on the ray tree (spectral/models/README.md, "Whitted"; models/whitted.h): at each
// hit
//   L = L_e + k_a·E_a + Σ_j V_j·f(r_j)·{k_d·(N·L_j) + k_s·(H_j·N)^m}·I_Lq,j
//       + k_s·L_reflekt + k_t·L_trans,
// L_reflekt traced along R, L_trans along T (refracted with n(λ), recursive_tracer.h for media,
// dispersion and termination). A material's local `model` is not used: Whitted's light term is
// the one above. On total internal reflection the k_t share goes along R (models/whitted.h).
// A material with a transparency mode does not refract: I_1 = the sum without k_t·L_trans is
// blended with what lies behind (models/transparency.h). Shadow rays are stopped by any surface,
// transparent or not.
#pragma once
#include "recursive_tracer.h"

namespace spectral {

template <int N>
class WhittedIntegrator : public RecursiveTracer<N> {
 public:
  WhittedIntegrator(const Scene& scene, const EmbreeScene& geometry, const SkipOptions& skip = {})
      : RecursiveTracer<N>(scene, geometry, skip) {
    if constexpr (N > 1)
      if (skip.oneLane) this->setOneLane(std::make_unique<WhittedIntegrator<1>>(scene, geometry, skip));
  }

 protected:
  SampledSpectrum<N> shadeHit(const Ray& ray, const Hit& hit, const typename RecursiveTracer<N>::Branch& b,
                              Sampler& sampler, RayCounters& counters) const override;
};

SPECTRAL_DECLARE_SHADING(WhittedIntegrator)

}  // namespace spectral
