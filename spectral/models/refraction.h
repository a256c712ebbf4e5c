// Refraction, Snell 1621 (spectral/models/README.md, "Refraction and total internal reflection"):
// n1·sin η = n2·sin ψ, η the angle of incidence, ψ the angle of the transmitted ray, with
// n = n(λ) per wavelength (dispersion).
//
// Conventions as in shading_context.h: directions point away from the surface point; `wi` is on
// the side the unit normal `n` points to (n·wi > 0, flip n first when the ray hits the back); the
// transmitted direction T points into the far medium (T·n < 0). eta = n1/n2, n1 the index on wi's
// side. Total internal reflection: n1 > n2 and sin η ≥ n2/n1; then nothing is transmitted and the
// functions return false. Exactly at the critical angle (sin ψ = 1) the transmitted ray would graze
// the surface and carry no energy (T_f = 1 − R_f = 0 there), so it counts as total reflection; to
// make that hold in float arithmetic, sin²ψ ≥ 1 − kTirEpsilon is total reflection. For glass→air
// (n = 1.5) this band is 2·10⁻⁷ rad (1.2·10⁻⁵°) of incidence angle: twice the rounding of cos η
// in float near the critical angle, far below any angle a test or a scene can resolve.
#pragma once
#include <Imath/ImathVec.h>

#include <algorithm>
#include <cmath>

#include "../core/sampled_spectrum.h"

namespace spectral {

inline constexpr float kTirEpsilon = 4.0f * 1.1920929e-7f;  // 4 ulp of 1 (FLT_EPSILON)

// cos ψ of the transmitted ray for cos η = cosI ∈ [0, 1] and eta = n1/n2. Returns false (and
// cosT = 0) on total internal reflection.
inline bool refractedCos(float cosI, float eta, float& cosT) {
  cosI = std::clamp(cosI, 0.0f, 1.0f);
  const float sin2I = std::max(0.0f, 1.0f - cosI * cosI);
  const float sin2T = eta * eta * sin2I;
  if (sin2T >= 1.0f - kTirEpsilon) {
    cosT = 0.0f;
    return false;
  }
  cosT = std::sqrt(1.0f - sin2T);
  return true;
}

// The transmitted direction T of the unit direction wi through a surface with unit normal n
// (n·wi ≥ 0), eta = n1/n2: T = −eta·wi + (eta·cos η − cos ψ)·n. Returns false on total
// internal reflection (wt is then left unchanged).
inline bool refract(const Imath::V3f& wi, const Imath::V3f& n, float eta, Imath::V3f& wt) {
  const float cosI = n.dot(wi);
  float cosT = 0.0f;
  if (!refractedCos(cosI, eta, cosT)) return false;
  wt = -eta * wi + (eta * std::clamp(cosI, 0.0f, 1.0f) - cosT) * n;
  wt.normalize();  // exact up to rounding already; keeps a unit vector after many bounces
  return true;
}
inline bool refract(const Imath::V3f& wi, const Imath::V3f& n, float n1, float n2, Imath::V3f& wt) {
  return refract(wi, n, n1 / n2, wt);
}

// sin of the critical angle n2/n1 (only meaningful for n1 > n2).
inline float criticalSin(float n1, float n2) { return n2 / n1; }

// Per-wavelength cos ψ for a dispersive interface: eta[i] = n1[i]/n2[i]. Wavelengths that are
// totally reflected get cos ψ = 0 and their bit in the returned mask (bit i = wavelength i).
template <int N>
unsigned refractedCos(float cosI, const SampledSpectrum<N>& eta, SampledSpectrum<N>& cosT) {
  static_assert(N <= 32, "mask holds at most 32 wavelengths");
  unsigned tir = 0;
  for (int i = 0; i < N; ++i) {
    float c = 0.0f;
    if (!refractedCos(cosI, eta[i], c)) tir |= 1u << i;
    cosT[i] = c;
  }
  return tir;
}

}  // namespace spectral
