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
inline float powerLobeFactor(float cosine, float exponent) {
  return cosine > 0.0f ? std::pow(std::min(cosine, 1.0f), exponent) : 0.0f;
}

template <int N>
SampledSpectrum<N> powerLobe(const SampledSpectrum<N>& coef, float cosine, float exponent, const SampledSpectrum<N>& I) {
  if (!(cosine > 0.0f)) return SampledSpectrum<N>(0.0f);
  return coef * I * std::pow(std::min(cosine, 1.0f), exponent);
}

}  // namespace spectral
