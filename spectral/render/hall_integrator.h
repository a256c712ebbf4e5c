// Hall's global model on the ray tree (spectral/models/README.md, "Hall"; models/hall.h): at each hit
//   L = L_e + k_a·E_a + Σ_j V_j·f(r_j)·{L_diffus,j + L_rspek,j + L_trans,j} + L_reflekt + L_trans
// with R_f and T_f = 1 − R_f from n(λ) on both sides of the interface (fresnel.h, conductors
// with n + ik), the filter factors F_r^d_r and F_t^d_t of the medium each secondary ray runs
// through (d its length), and the transmitted highlight L_trans,j of lights beyond the surface
// (shadow rays from the far side; models/transmission_highlight.h). Whether k_s (the lecture) or
// k_t (Hall's paper) multiplies the transmitted terms is the material's
// `hall_transmission_coefficient`. Total internal reflection: R_f = 1, no transmitted ray.
// Every material with a non-zero k_s or k_t must have an index of refraction (R_f needs it).
#pragma once
#include "recursive_tracer.h"

namespace spectral {

template <int N>
class HallIntegrator : public RecursiveTracer<N> {
 public:
  // Throws std::invalid_argument naming a material with k_s or k_t but no "ior".
  HallIntegrator(const Scene& scene, const EmbreeScene& geometry, const SkipOptions& skip = {});

 protected:
  SampledSpectrum<N> shadeHit(const Ray& ray, const Hit& hit, const typename RecursiveTracer<N>::Branch& b,
                              Sampler& sampler, RayCounters& counters) const override;
};

SPECTRAL_DECLARE_SHADING(HallIntegrator)

}  // namespace spectral
