// POV-Ray light_source blocks for the scene's lights, and how exactly each maps
// (point, spot, parallel: exact; area lights as grids of Lambertian spotlights; goniometric
// tables as a fitted spotlight).
#pragma once
#include <string>

#include "fidelity.h"
#include "spectral/color/rgb_colorspace.h"
#include "spectral/scene/scene.h"

namespace spectral::compare {

// The light_source block of `light` (empty for an ambient light: POV-Ray's ambient_light
// carries those), its fidelity rows named after the light.
std::string povLight(const spectral::Light& light, const spectral::RgbColorSpace& cs, FidelityTable& fid);

// The POV-Ray spotlight that best fits a goniometric table, averaged over C: I(γ) ≈ i0·cos^t(γ)
// for γ < cone, 0 beyond; `maxRelError` is the largest deviation from the averaged table over
// its vertical angles, relative to i0.
struct GoniometricSpotFit {
  double i0 = 0.0, tightness = 0.0, coneDeg = 90.0, maxRelError = 0.0;
  // The last angle with light before the cone's edge: POV-Ray's spotlight `radius`, whose
  // smooth step to `falloff` = coneDeg stands for the table's linear fall to its first zero.
  double innerDeg = 90.0;
  bool rotationallySymmetric = true;
  // The table sends most light into γ > 90° (e.g. a 90–180° uplight): the spotlight points
  // against the table's axis, and γ above is measured from that reversed axis.
  bool reversed = false;
};
GoniometricSpotFit fitGoniometricSpot(const spectral::GoniometricTable& t);

}  // namespace spectral::compare
