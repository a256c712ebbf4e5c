// Diffuse reflection, Lambert (spectral/models/README.md, "Diffuse reflection (Lambert)"):
//   L_diffus(λ) = k_d(λ)·cos θ·I_Lq(λ) for |θ| ≤ 90°, else 0, with cos θ = N·L.
// Convention: this is the lecture's model taken literally. There is no 1/π: a white (k_d = 1)
// surface lit head-on by I_Lq reflects radiance I_Lq, not I_Lq/π. Distance attenuation f(r) is
// applied by the caller (the local model sum), not here.
#pragma once
#include "../core/sampled_spectrum.h"

namespace spectral {

template <int N>
SampledSpectrum<N> lambert(const SampledSpectrum<N>& kd, float cosTheta, const SampledSpectrum<N>& I) {
  if (!(cosTheta > 0.0f)) return SampledSpectrum<N>(0.0f);
  return kd * I * cosTheta;
}

}  // namespace spectral
