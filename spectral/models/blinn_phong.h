// Specular reflection, Blinn 1977 in the Blinn–Phong form (spectral/models/README.md, "Blinn-Phong highlight"):
//   L_rspek(λ) = k_s(λ)·cos^m(γ')·I_Lq(λ), cos γ' = N·H, H = (L + A)/|L + A|.
// Negative N·H gives 0; whether the light is in front of the surface (N·L > 0) is the local
// model's test.
#pragma once
#include <algorithm>
#include <cmath>

#include "../core/sampled_spectrum.h"

namespace spectral {

template <int N>
SampledSpectrum<N> blinnPhongSpecular(const SampledSpectrum<N>& ks, float cosGammaPrime, float m,
                                      const SampledSpectrum<N>& I) {
  if (!(cosGammaPrime > 0.0f)) return SampledSpectrum<N>(0.0f);
  return ks * I * std::pow(std::min(cosGammaPrime, 1.0f), m);
}

}  // namespace spectral
