// A material's coefficients evaluated at the sampled wavelengths (and, for textured
// coefficients, at the surface point's (u, v)): what every local model reads.
#pragma once
#include "../core/sampled_spectrum.h"
#include "../core/wavelengths.h"
#include "../scene/scene.h"
#include "texture_lookup.h"

namespace spectral {

template <int N>
struct SurfaceCoefficients {
  SampledSpectrum<N> ka, kd, ks, emission;
  float m = 1.0f;
  // The interface's index n(λ) + ik(λ) (sampled when the material has an IOR; k = 0 and
  // conductor = false for dielectrics): the Fresnel term of `blinn`.
  SampledSpectrum<N> n{1.0f}, k{0.0f};
  bool conductor = false;

  // Untextured coefficients (a textured k_a or k_d gives its mean, Material::ka / kd).
  static SurfaceCoefficients at(const Material& mat, const SampledWavelengths<N>& w) {
    SurfaceCoefficients c;
    c.ka = mat.ka.sample(w);
    c.kd = mat.kd.sameAs(mat.ka) ? c.ka : mat.kd.sample(w);  // k_a = k_d is common: evaluated once
    c.ks = mat.ks.sample(w);
    c.emission = mat.emission.sample(w);
    c.m = mat.m;
    if (mat.hasIor) {
      c.n = mat.ior.sampleN(w);
      c.conductor = mat.ior.isConductor();
      if (c.conductor) c.k = mat.ior.sampleK(w);
    }
    return c;
  }
  // With textured k_a / k_d looked up at (u, v).
  static SurfaceCoefficients at(const Material& mat, const SampledWavelengths<N>& w, float u, float v) {
    SurfaceCoefficients c = at(mat, w);
    if (mat.kaTexture) c.ka = textureValue(*mat.kaTexture, u, v, w);
    if (mat.kdTexture) c.kd = textureValue(*mat.kdTexture, u, v, w);
    return c;
  }
};

}  // namespace spectral
