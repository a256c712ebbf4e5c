// The `blinn` local model (spectral/models/README.md, "Local models"): Lambert plus Blinn's
// Torrance–Sparrow highlight,
//   {L_diffus + L_rspek} = k_d·(N·L)·I_Lq + k_s·D·G·F(θ, λ)/(N·A)·I_Lq
// (lambert.h, torrance_sparrow.h, microfacet.h, fresnel.h), F from the material's n(λ) (+ ik(λ))
// seen from the scene's space (index 1). Keys: "distribution" (gaussian | beckmann |
// trowbridge-reitz, default beckmann) and "roughness" (default 0.3; Trowbridge–Reitz in (0, 1]);
// the material must give an "ior" (or "n"/"k").
#pragma once
#include <string>
#include <vector>

#include "../lambert.h"
#include "../light_spectra.h"
#include "../lights/light_parsing.h"
#include "../microfacet.h"
#include "../shading_context.h"
#include "../torrance_sparrow.h"

namespace spectral {

struct Material;

// The incident medium's index for the Fresnel term (the scene's space is air/vacuum).
inline constexpr float kAmbientMediumIndex = 1.0f;

struct BlinnModel {
  static constexpr const char* kName = "blinn";
  static constexpr const char* kTitle = "blinn (Torrance–Sparrow)";  // in messages
  static constexpr bool kUsesOpenGLColors = false;
  static constexpr const char* kIorRequired =
      "the blinn model takes its Fresnel term F from the facet's index of refraction: add \"ior\" "
      "(e.g. 1.5, \"N-BK7\", \"gold\") or \"n\" (and \"k\" for a metal)";
  // Gaussian: the angle scale in radians, Beckmann: the RMS slope, Trowbridge–Reitz: the
  // ellipsoid eccentricity c3, all in (0, 1] for useful surfaces.
  MicrofacetDistribution distribution = MicrofacetDistribution::Beckmann;
  float roughness = 0.3f;

  template <int N, class Coeffs>
  SampledSpectrum<N> lightTerm(const Coeffs& c, const ShadingContext& ctx, const LightSpectra<N>& l, float cosTheta) const {
    SampledSpectrum<N> L = lambert(c.kd, cosTheta, l.I);
    const Imath::V3f H = ctx.H();  // once for D, G and F
    const float g = torranceSparrowGeometry(ctx, H, distribution, roughness);
    if (g > 0.0f) {
      const SampledSpectrum<N> F = facetFresnel(ctx.A.dot(H), kAmbientMediumIndex, c.n, c.k, c.conductor);
      L += torranceSparrowSpecular(c.ks, g, F, l.I);
    }
    return L;
  }

  static std::vector<std::string> keys() { return {"distribution", "roughness"}; }
  static BlinnModel parse(const ObjectReader& r);
  std::string describe(const Material& m) const;
};

// "gaussian", "beckmann", "trowbridge-reitz".
const char* microfacetDistributionName(MicrofacetDistribution d);

}  // namespace spectral
