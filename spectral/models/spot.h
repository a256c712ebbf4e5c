// The spot light's law (spectral/models/README.md, "Spot light"):
//   I_Lq(λ, δ) = cos^c_s(δ)·I_Lq(λ) for δ < α, else 0,
// δ the angle between the spot's main direction L_s and the ray from the light to P, α the cone
// angle, c_s the concentration exponent. The OpenGL model's spot factor s = max(−L·L_s, 0)^k
// inside the cone, 0 outside, is the same function (−L·L_s = cos δ; k = c_s).
#pragma once
#include <algorithm>
#include <cmath>
#include <numbers>

namespace spectral {

inline float cosOfDegrees(float deg) { return std::cos(deg * std::numbers::pi_v<float> / 180.0f); }

// cosDelta = cos δ, cosAlpha = cos α (δ < α ⇔ cos δ > cos α for angles in [0°, 180°]).
inline float spotFactor(float cosDelta, float cosAlpha, float exponent) {
  if (!(cosDelta > cosAlpha)) return 0.0f;
  const float c = std::min(std::max(cosDelta, 0.0f), 1.0f);
  if (exponent == 0.0f) return 1.0f;  // cos⁰ = 1 inside the cone, also at δ = 90°
  return std::pow(c, exponent);
}

}  // namespace spectral
