// Specular reflection, Blinn 1977 in the Blinn–Phong form (spectral/models/README.md, "Blinn-Phong highlight"):
//   L_rspek(λ) = k_s(λ)·cos^m(γ')·I_Lq(λ), cos γ' = N·H, H = (L + A)/|L + A|.
// Negative N·H gives 0; whether the light is in front of the surface (N·L > 0) is the local
// model's test.
#pragma once
#include "power_lobe.h"

namespace spectral {

template <int N>
SampledSpectrum<N> blinnPhongSpecular(const SampledSpectrum<N>& ks, float cosGammaPrime, float m,
                                      const SampledSpectrum<N>& I) {
  return powerLobe(ks, cosGammaPrime, m, I);
}

}  // namespace spectral
