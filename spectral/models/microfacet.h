// The microfacet terms of the Torrance–Sparrow model in Blinn's form (Blinn, "Models of Light
// Reflection for Computer Synthesized Pictures", SIGGRAPH 1977); spectral/models/README.md,
// "Torrance–Sparrow highlight".
//
// D, the distribution of facet normals, as a function of cos α = N·H (α the angle between the
// surface normal and the facet normal H that mirrors L into A) and a roughness m. Blinn scales
// each choice so that D = 1 for facets along N (α = 0), which keeps k_s the peak's weight; the
// same is done here for all three:
//   Gaussian (Torrance–Sparrow 1967)   D = exp(−(α/m)²),                 m: angle scale, radians
//   Beckmann (1963)                    D = exp(−tan²α/m²) / cos⁴α,       m: RMS facet slope
//   Trowbridge–Reitz (1975)            D = (m² / (cos²α·(m² − 1) + 1))², m = c3: eccentricity, 0 < m ≤ 1
// (Beckmann's own normalisation 1/(π·m²) is left out as the scaling to D(0) = 1.) D = 0 for
// N·H ≤ 0.
//
// G, the geometric attenuation by masking and shadowing of V-groove facets (Torrance–Sparrow,
// as Blinn writes it):
//   G = min(1, 2(N·H)(N·A)/(A·H), 2(N·H)(N·L)/(A·H)).
#pragma once
#include <algorithm>
#include <cmath>

namespace spectral {

// The distribution D of Blinn's choices.
enum class MicrofacetDistribution { Gaussian, Beckmann, TrowbridgeReitz };

inline float microfacetD(MicrofacetDistribution d, float cosAlpha, float m) {
  if (!(cosAlpha > 0.0f)) return 0.0f;
  const double c = std::min(static_cast<double>(cosAlpha), 1.0);
  const double mm = std::max(static_cast<double>(m), 1e-12);
  double v = 0.0;
  switch (d) {
    case MicrofacetDistribution::Gaussian: {
      const double a = std::acos(c) / mm;
      v = std::exp(-a * a);
      break;
    }
    case MicrofacetDistribution::Beckmann: {
      const double c2 = c * c;
      const double tan2 = (1.0 - c2) / c2;
      v = std::exp(-tan2 / (mm * mm)) / (c2 * c2);
      break;
    }
    case MicrofacetDistribution::TrowbridgeReitz: {
      const double m2 = mm * mm;
      const double q = m2 / (c * c * (m2 - 1.0) + 1.0);
      v = q * q;
      break;
    }
  }
  if (!std::isfinite(v)) return 0.0f;  // 0·∞ at grazing facets of a rough surface: no light there
  return static_cast<float>(std::min(v, 3.0e38));
}

inline float microfacetG(float NdotH, float NdotA, float NdotL, float AdotH) {
  if (!(AdotH > 0.0f) || !(NdotH > 0.0f)) return 0.0f;
  const float a = 2.0f * NdotH * std::max(NdotA, 0.0f) / AdotH;
  const float b = 2.0f * NdotH * std::max(NdotL, 0.0f) / AdotH;
  return std::min({1.0f, a, b});
}

}  // namespace spectral
