// Transparency without refraction (spectral/models/README.md, same section), I_1 the near
// surface's own radiance, I_2 what lies behind it along the same ray:
//   interpolated  I = (1 − k_t)·I_1 + k_t·I_2        (k_t a scalar, 0..1)
//   screen door   I ∈ {I_1, I_2}: the pixel shows I_2 where its mask value is below k_t, so that
//                 a fraction k_t of the pixels shows what is behind
//   filtered      I(λ) = I_1(λ) + k_t(λ)·I_2(λ)
// The screen door's mask is the ordered-dither (Bayer) matrix of 8 × 8 pixels, tiled over the
// image: its 64 thresholds (b + ½)/64, b = 0..63, are spread so that every 8 × 8 block shows
// I_2 in exactly round(64·k_t) pixels (k_t resolved in steps of 1/64).
#pragma once
#include <cstdint>

#include "../core/sampled_spectrum.h"

namespace spectral {

template <int N>
SampledSpectrum<N> interpolatedTransparency(float kt, const SampledSpectrum<N>& I1, const SampledSpectrum<N>& I2) {
  return I1 * (1.0f - kt) + I2 * kt;
}

template <int N>
SampledSpectrum<N> filteredTransparency(const SampledSpectrum<N>& kt, const SampledSpectrum<N>& I1,
                                        const SampledSpectrum<N>& I2) {
  return I1 + kt * I2;
}

// The Bayer index b(x, y) in 0..63 of the 8 × 8 ordered-dither matrix: the bits of x ⊕ y and y
// interleaved and reversed (the recursive construction M_2n = [4M_n, 4M_n + 2; 4M_n + 3, 4M_n + 1]).
inline int bayerIndex8(std::uint32_t x, std::uint32_t y) {
  const std::uint32_t xs = (x ^ y) & 7u, ys = y & 7u;
  int b = 0;
  for (int bit = 0; bit < 3; ++bit) {
    // level `bit` (from the least significant coordinate bit) lands at the most significant pair.
    const int shift = 2 * (2 - bit);
    b |= static_cast<int>(((xs >> bit) & 1u) << (shift + 1) | ((ys >> bit) & 1u) << shift);
  }
  return b;
}
inline float screenDoorThreshold(std::uint32_t x, std::uint32_t y) {
  return (static_cast<float>(bayerIndex8(x, y)) + 0.5f) / 64.0f;
}
// Whether pixel (x, y) shows I_2 for a transparency k_t.
inline bool screenDoorShowsBehind(float kt, std::uint32_t x, std::uint32_t y) { return screenDoorThreshold(x, y) < kt; }

template <int N>
SampledSpectrum<N> screenDoorTransparency(float kt, std::uint32_t x, std::uint32_t y, const SampledSpectrum<N>& I1,
                                          const SampledSpectrum<N>& I2) {
  return screenDoorShowsBehind(kt, x, y) ? I2 : I1;
}

}  // namespace spectral
