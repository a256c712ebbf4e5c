// Highlights of light that passes through a transparent surface towards the viewer.
//
// Specular transmission (spectral/models/README.md, "Transmission highlight"):
// L_tspek(λ) = k_t(λ)·cos^p(φ)·I_Lq(λ), cos φ = T·V, p > 0. T is the transmitted (refracted)
// direction of the viewing vector A; V the helper vector of the lecture, the direction in which
// light must leave the surface point on the far side to reach the viewer ideally. Here V is the
// unit vector from the point towards the light on the far side (V = L): the highlight is
// brightest, cos φ = 1, when the light lies exactly along T. Negative cos φ gives 0.
//
// Hall's transmitted highlight (spectral/models/README.md, "Hall"): L_trans,j = k·(H'·N)^m·T_f(θ,λ)·I_Lq,j
// with the generalised half vector H' ∝ −(n1·L + n2·A), n1 the index of the medium the light is in
// (the far side), n2 the viewer's. At perfect refraction (the light seen exactly through the
// interface, Snell's law about N) n1·L + n2·A is parallel to N, so |H'·N| = 1 there; the sign of
// H' depends on which side is denser, so the cosine is taken as |H'·N| (the line of H' is the
// facet normal that refracts L into A). For n1 = n2 the vector vanishes as L → −A: there is no
// interface to refract at, and the highlight is 0 (zero vector, cosine 0).
#pragma once
#include <Imath/ImathVec.h>

#include <algorithm>
#include <cmath>

#include "../core/sampled_spectrum.h"
#include "power_lobe.h"

namespace spectral {

template <int N>
SampledSpectrum<N> transmissionHighlight(const SampledSpectrum<N>& kt, float cosPhi, float p, const SampledSpectrum<N>& I) {
  return powerLobe(kt, cosPhi, p, I);
}

// The same with cos φ per wavelength (T(λ) differs where n(λ) does).
template <int N>
SampledSpectrum<N> transmissionHighlight(const SampledSpectrum<N>& kt, const SampledSpectrum<N>& cosPhi, float p,
                                         const SampledSpectrum<N>& I) {
  SampledSpectrum<N> r;
  for (int i = 0; i < N; ++i) r[i] = cosPhi[i] > 0.0f ? kt[i] * I[i] * powerLobeFactor(cosPhi[i], p) : 0.0f;
  return r;
}

// H' = −(nLight·L + nView·A)/|…| for unit L (towards the light, far side) and A (towards the
// viewer); the zero vector when the sum vanishes.
inline Imath::V3f hallHalfVector(const Imath::V3f& L, const Imath::V3f& A, float nLight, float nView) {
  const Imath::V3f h = -(nLight * L + nView * A);
  const float len = h.length();
  return len > 0.0f ? h / len : Imath::V3f(0.0f);
}

// |H'·N| per wavelength for indices nLight(λ), nView(λ) (dispersion moves the highlight).
template <int N>
SampledSpectrum<N> hallHalfVectorCos(const Imath::V3f& L, const Imath::V3f& A, const Imath::V3f& Nrm,
                                     const SampledSpectrum<N>& nLight, const SampledSpectrum<N>& nView) {
  SampledSpectrum<N> c;
  for (int i = 0; i < N; ++i) c[i] = std::min(std::fabs(hallHalfVector(L, A, nLight[i], nView[i]).dot(Nrm)), 1.0f);
  return c;
}

// Hall's L_trans,j before f(r_j): coef·(H'·N)^m·T_f·I, coef k_s (lecture) or k_t (Hall's paper).
template <int N>
SampledSpectrum<N> hallTransmittedHighlight(const SampledSpectrum<N>& coef, const SampledSpectrum<N>& cosHN, float m,
                                            const SampledSpectrum<N>& Tf, const SampledSpectrum<N>& I) {
  SampledSpectrum<N> r;
  for (int i = 0; i < N; ++i) r[i] = cosHN[i] > 0.0f ? coef[i] * std::pow(cosHN[i], m) * Tf[i] * I[i] : 0.0f;
  return r;
}

}  // namespace spectral
