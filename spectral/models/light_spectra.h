// The spectra a light brings at the sampled wavelengths (spectral/models/README.md, "Light
// sources"): I_Lq(λ) (M(λ) for an area light, E_a(λ) for ambient light) and the OpenGL model's
// per-light colours C_Lamb, C_Ldiff, C_Lspek. What a local model multiplies by a sample's factor.
#pragma once
#include "../core/sampled_spectrum.h"

namespace spectral {

template <int N>
struct LightSpectra {
  SampledSpectrum<N> I, glAmbient, glDiffuse, glSpecular;
};

}  // namespace spectral
