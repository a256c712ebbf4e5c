// The cosine power lobe every highlight of the lecture shares: coef(λ)·cos^e(angle)·I(λ) for
// cos > 0, and 0 otherwise (the light farther than 90° from the lobe's axis). cos is clamped to 1
// against rounding. Phong (phong.h), Blinn–Phong (blinn_phong.h) and the transmission highlight
// (transmission_highlight.h) differ only in which cosine they pass.
#pragma once
#include <algorithm>
#include <cmath>

#include "../core/sampled_spectrum.h"

namespace spectral {

// cos^e for cos > 0, else 0.
// c^e for c in (0, 1]. For e = 1 (the scene file's default exponent) that is c itself, without
// the call: glibc's powf is within 0.82 ULP of the exact value, so it returns c there too.
inline float lobePower(float c, float exponent) { return exponent == 1.0f ? c : std::pow(c, exponent); }

inline float powerLobeFactor(float cosine, float exponent) {
  return cosine > 0.0f ? lobePower(std::min(cosine, 1.0f), exponent) : 0.0f;
}

template <int N>
SampledSpectrum<N> powerLobe(const SampledSpectrum<N>& coef, float cosine, float exponent, const SampledSpectrum<N>& I) {
  if (!(cosine > 0.0f)) return SampledSpectrum<N>(0.0f);
  return coef * I * lobePower(std::min(cosine, 1.0f), exponent);
}

}  // namespace spectral
