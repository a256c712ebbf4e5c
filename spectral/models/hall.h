// Hall's global model (spectral/models/README.md, "Hall"; Hall & Greenberg 1983):
//   L = L_ambient + Σ_j f(r_j)·{L_diffus,j + L_rspek,j + L_trans,j} + L_reflekt + L_trans,
//   L_diffus,j = max(k_d·(N·L_j)·I_Lq,j, 0)
//   L_rspek,j  = k_s·(H_j·N)^m·R_f(θ,λ)·I_Lq,j          (cos θ = N·L_j, the light's incidence)
//   L_trans,j  = k·(H'_j·N)^m·T_f(θ,λ)·I_Lq,j            (transmission_highlight.h)
//   L_reflekt  = k_s·R_f(η,λ)·F_r(λ)^d_r·L_r             (cos η = N·A)
//   L_trans    = k·T_f(ψ,λ)·F_t(λ)^d_t·L_t               (T_f(ψ) = 1 − R_f(η): Fresnel
//                                                          transmittance is the same seen from
//                                                          either side of the interface)
// with R_f the unpolarised Fresnel reflectance from n(λ) (fresnel.h), T_f = 1 − R_f, and k the
// material's choice of coefficient for the transmitted terms: k_s as the lecture writes, or k_t
// as in Hall's paper (MaterialOptics::hallTransmission). Total internal reflection needs no
// special case: R_f = 1 and T_f = 0 there.
#pragma once
#include <algorithm>

#include "../core/sampled_spectrum.h"
#include "beer.h"
#include "blinn_phong.h"
#include "shading_context.h"

namespace spectral {

// {L_diffus,j + L_rspek,j} before f(r_j): Rf the Fresnel reflectance at cos θ = N·L_j.
template <int N>
SampledSpectrum<N> hallLightTerm(const SampledSpectrum<N>& kd, const SampledSpectrum<N>& ks, float m,
                                 const ShadingContext& ctx, const SampledSpectrum<N>& Rf, const SampledSpectrum<N>& I) {
  const float cosTheta = ctx.NdotL();
  if (!(cosTheta > 0.0f)) return SampledSpectrum<N>(0.0f);
  return kd * I * cosTheta + blinnPhongSpecular(ks * Rf, ctx.NdotH(), m, I);
}

// L_reflekt = k_s·R_f(η)·F_r^d_r·L_r.
template <int N>
SampledSpectrum<N> hallReflected(const SampledSpectrum<N>& ks, const SampledSpectrum<N>& Rf, const SampledSpectrum<N>& Fr,
                                 float dr, const SampledSpectrum<N>& Lr) {
  return ks * Rf * filterFactor(Fr, dr) * Lr;
}

// L_trans = k·T_f(ψ)·F_t^d_t·L_t.
template <int N>
SampledSpectrum<N> hallTransmitted(const SampledSpectrum<N>& k, const SampledSpectrum<N>& Tf, const SampledSpectrum<N>& Ft,
                                   float dt, const SampledSpectrum<N>& Lt) {
  return k * Tf * filterFactor(Ft, dt) * Lt;
}

}  // namespace spectral
