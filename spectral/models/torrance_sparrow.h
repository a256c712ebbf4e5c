// Specular reflection of the Blinn local model, Torrance–Sparrow microfacets
// (spectral/models/README.md, "Torrance–Sparrow highlight"):
//   L_rspek(λ) = k_s(λ)·D·G·F(θ, λ)/(N·A)·I_Lq(λ),
// D and G from microfacet.h, F the unpolarised Fresnel reflectance of the facet (fresnel.h) at
// the angle θ between L and H (cos θ = L·H = A·H), spectral through n(λ) of a dielectric or
// n(λ) + ik(λ) of a conductor. Zero when the viewer is below the surface (N·A ≤ 0); the N·L > 0
// test is the local model's.
#pragma once
#include <algorithm>

#include "../core/sampled_spectrum.h"
#include "fresnel.h"
#include "microfacet.h"
#include "shading_context.h"

namespace spectral {

// F(θ, λ) for light arriving from a medium of index n1 at a facet of index n(λ) (+ ik(λ) when
// `conductor`).
template <int N>
SampledSpectrum<N> facetFresnel(float cosTheta, float n1, const SampledSpectrum<N>& n, const SampledSpectrum<N>& k,
                                bool conductor) {
  SampledSpectrum<N> F;
  for (int i = 0; i < N; ++i)
    F[i] = conductor ? fresnelConductor(cosTheta, n1, n[i], k[i]) : fresnelDielectric(cosTheta, n1, n[i]);
  return F;
}

// D·G/(N·A): the geometric part, independent of λ (0 when N·A ≤ 0 or A·H ≤ 0), with H = ctx.H().
inline float torranceSparrowGeometry(const ShadingContext& ctx, const Imath::V3f& H, MicrofacetDistribution d, float m) {
  const float NdotA = ctx.NdotA(), NdotH = ctx.N.dot(H), AdotH = ctx.A.dot(H);
  if (!(NdotA > 0.0f) || !(AdotH > 0.0f)) return 0.0f;
  const float D = microfacetD(d, NdotH, m);
  const float G = microfacetG(NdotH, NdotA, ctx.NdotL(), AdotH);
  const float v = D * G / NdotA;
  return std::isfinite(v) ? v : 0.0f;
}

// L_rspek from the geometric part g = torranceSparrowGeometry() and F at the facet's angle.
template <int N>
SampledSpectrum<N> torranceSparrowSpecular(const SampledSpectrum<N>& ks, float g, const SampledSpectrum<N>& F,
                                           const SampledSpectrum<N>& I) {
  if (!(g > 0.0f)) return SampledSpectrum<N>(0.0f);
  return ks * F * I * g;
}

}  // namespace spectral
