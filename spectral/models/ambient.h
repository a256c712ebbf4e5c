// Ambient light (spectral/models/README.md, "Ambient reflection"): L_ambient(λ) = k_a(λ)·E_a(λ), k_a in 0..1.
// E_a is the ambient illuminance every direction brings; the model has no geometry.
#pragma once
#include "../core/sampled_spectrum.h"

namespace spectral {

template <int N>
SampledSpectrum<N> ambient(const SampledSpectrum<N>& ka, const SampledSpectrum<N>& Ea) {
  return ka * Ea;
}

}  // namespace spectral
