// Spot light (spectral/models/README.md, "Spot light"): a point light whose intensity falls off
// around its main axis L_s = `direction`: factor f(r)·cos^c_s(δ) for δ < α, else 0 (spot.h),
// δ the angle between L_s and the ray from the light to P. Scene file: {"type": "spot",
// "position", "direction", "I", "exponent" (c_s), "angle" (α, degrees), "attenuation"}.
#pragma once
#include <Imath/ImathVec.h>

#include "../spot.h"
#include "attenuation.h"
#include "light_parsing.h"
#include "light_sample.h"
#include "point_light.h"

namespace spectral {

struct SpotLight {
  static constexpr const char* kType = "spot";
  static constexpr bool kExtended = false;
  Imath::V3f position{0, 0, 0};
  Imath::V3f direction{0, -1, 0};  // the main axis L_s
  float exponent = 1.0f;           // c_s
  float angleDeg = 180.0f;         // α
  Attenuation attenuation;

  int sampleCount() const { return 1; }
  bool sample(const Imath::V3f& P, int, float, float, LightSample& s) const {
    if (!towardsPoint(position, P, s)) return false;
    s.factor = attenuation.at(s.distance);
    const float axisLen = direction.length();
    const float cosDelta = axisLen > 0.0f ? (-s.L).dot(direction / axisLen) : -1.0f;
    s.factor *= spotFactor(cosDelta, cosOfDegrees(angleDeg), exponent);
    return true;
  }
  bool canReach(const Imath::V3f&, const Imath::V3f&) const { return true; }
  bool fadesWithDistance() const { return true; }

  static std::vector<std::string> keys();
  static SpotLight parse(const ObjectReader& r, PartContext& ctx, Spectrum& intensity);
  std::string describe() const;
};

}  // namespace spectral
