// Fog / depth cueing (spectral/models/README.md, "Fog"):
//   I = k·I_o + (1 − k)·I_N,
// I_o the object's colour, I_N(λ) the fog colour, and the weight k falling from k_max to k_min as
// the distance l from the viewer grows from the near to the far distance. The law between them
// is linear, as OpenGL's GL_LINEAR fog (whose factor (end − l)/(end − start) is this k for
// k_max = 1, k_min = 0), and k is clamped outside:
//   k = k_max for l ≤ near,  k = k_min for l ≥ far,
//   k = k_min + (k_max − k_min)·(far − l)/(far − near) in between.
// l is the Euclidean distance along the viewing ray (not the eye-space depth); a ray that hits
// nothing has l = ∞ and shows k_min·0 + (1 − k_min)·I_N.
#pragma once
#include <cmath>

#include "../core/sampled_spectrum.h"
#include "../scene/scene.h"

namespace spectral {

inline float fogWeight(const Fog& f, float l) {
  if (!(l > f.nearDistance)) return f.kMax;  // also l = NaN: treated as near
  if (l >= f.farDistance) return f.kMin;
  return f.kMin + (f.kMax - f.kMin) * (f.farDistance - l) / (f.farDistance - f.nearDistance);
}

// Colour: a SampledSpectrum<N>, or an exact XYZ (the per-surface reduction blends the fog into
// a sample's exact colour, renderer.cpp): the law is linear, so it holds for either.
template <class Colour>
Colour applyFog(const Colour& Io, const Colour& IN, float k) {
  return Io * k + IN * (1.0f - k);
}

// Whether the fog changes anything: k ≡ 1 (k_min = k_max = 1) leaves every colour as it is.
inline bool fogIsActive(const Fog& f) { return !(f.kMin == 1.0f && f.kMax == 1.0f); }

}  // namespace spectral
