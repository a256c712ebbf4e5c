// Specular reflection, Phong 1975 (spectral/models/README.md, "Phong highlight"):
//   L_rspek(λ) = W(θ)·cos^m(γ)·I_Lq(λ), cos γ = L·R, with W(θ) = k_s(λ) as the lecture uses it.
// R is the reflection of the viewer direction A about N (ShadingContext::R). Negative cos γ
// (the light farther than 90° from the mirror direction) gives 0. Whether the light is in front
// of the surface at all (N·L > 0) is the local model's test, not this term's.
#pragma once
#include "power_lobe.h"

namespace spectral {

template <int N>
SampledSpectrum<N> phongSpecular(const SampledSpectrum<N>& ks, float cosGamma, float m, const SampledSpectrum<N>& I) {
  return powerLobe(ks, cosGamma, m, I);
}

}  // namespace spectral
