// Absorption in a medium (spectral/models/README.md, "Beer–Lambert absorption"):
// I = I_0·e^(−a(λ)·l), a ≥ 0 per unit length, l the path length in the medium; and Hall's
// filter factor F(λ)^d of a filter transmittance F per unit length over a distance d
// (spectral/models/README.md, "Hall").
// Both are evaluated per sampled wavelength. A segment that never ends (l = ∞, a ray leaving
// through an open medium) keeps nothing where a > 0 (F < 1) and everything where a = 0 (F = 1):
// 0·∞ is taken as 0, never NaN.
#pragma once
#include <cmath>

#include "../core/sampled_spectrum.h"

namespace spectral {

inline float beerTransmittance(float a, float l) {
  if (!(a > 0.0f) || !(l > 0.0f)) return 1.0f;
  return std::exp(-a * l);  // l = ∞ gives exp(−∞) = 0
}

template <int N>
SampledSpectrum<N> beerTransmittance(const SampledSpectrum<N>& a, float l) {
  SampledSpectrum<N> t;
  for (int i = 0; i < N; ++i) t[i] = beerTransmittance(a[i], l);
  return t;
}

// F^d for F in [0, 1]: F = 1 or d = 0 gives 1 (also for F = 0: no distance, no filter).
inline float filterFactor(float F, float d) {
  if (!(d > 0.0f) || F >= 1.0f) return 1.0f;
  if (!(F > 0.0f)) return 0.0f;
  return std::pow(F, d);  // d = ∞ gives 0 for F < 1
}

template <int N>
SampledSpectrum<N> filterFactor(const SampledSpectrum<N>& F, float d) {
  SampledSpectrum<N> t;
  for (int i = 0; i < N; ++i) t[i] = filterFactor(F[i], d);
  return t;
}

}  // namespace spectral
