// Whitted's global model (spectral/models/README.md, "Whitted"; Whitted 1980):
//   L = L_ambient + Σ_j f(r_j)·{L_diffus,j + L_rspek,j} + k_s·L_reflekt + k_t·L_trans,
//   L_diffus,j = k_d·(N·L_j)·I_Lq,j for N·L_j > 0,  L_rspek,j = k_s·(H_j·N)^m·I_Lq,j,
// L_reflekt and L_trans the radiance arriving along R and T (traced recursively by the
// integrator). This file holds the two brackets; the integrator chooses where to evaluate them.
//
// Total internal reflection: there is no transmitted ray. The formula leaves k_t·L_trans
// undefined there; this implementation sends the transmitted share along R, i.e. the specular
// part becomes (k_s + k_t)·L_reflekt (the light that would have been transmitted is reflected,
// none is lost; total reflection is what the interface does to it).
#pragma once
#include "../core/sampled_spectrum.h"
#include "blinn_phong.h"
#include "lambert.h"
#include "shading_context.h"

namespace spectral {

// {L_diffus,j + L_rspek,j} for a light of intensity I at ctx.L, before f(r_j); 0 behind the surface.
template <int N>
SampledSpectrum<N> whittedLightTerm(const SampledSpectrum<N>& kd, const SampledSpectrum<N>& ks, float m,
                                    const ShadingContext& ctx, const SampledSpectrum<N>& I) {
  const float cosTheta = ctx.NdotL();
  if (!(cosTheta > 0.0f)) return SampledSpectrum<N>(0.0f);
  return lambert(kd, cosTheta, I) + blinnPhongSpecular(ks, ctx.NdotH(), m, I);
}

// k_s·L_reflekt + k_t·L_trans. With total internal reflection the caller passes L_reflekt as
// L_trans (the transmitted share follows R).
template <int N>
SampledSpectrum<N> whittedSpecular(const SampledSpectrum<N>& ks, const SampledSpectrum<N>& Lr, const SampledSpectrum<N>& kt,
                                   const SampledSpectrum<N>& Lt) {
  return ks * Lr + kt * Lt;
}

}  // namespace spectral
