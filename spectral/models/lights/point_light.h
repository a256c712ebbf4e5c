// Point light (spectral/models/README.md, "Point light"): intensity I_Lq(λ) from a position,
// the same in every direction, attenuated by f(r) (attenuation.h). What reaches P: factor f(r)
// along L = (position − P)/r. Scene file: {"type": "point", "position", "I", "attenuation"}.
#pragma once
#include <Imath/ImathVec.h>

#include <cmath>

#include "../../core/vector_length.h"
#include "attenuation.h"
#include "light_parsing.h"
#include "light_sample.h"

namespace spectral {

// The direction and distance from P to a point light at `position`; false at the light itself.
inline bool towardsPoint(const Imath::V3f& position, const Imath::V3f& P, LightSample& s) {
  const Imath::V3f d = position - P;
  const float r = vectorLength(d);
  if (!(r > 0.0f) || !std::isfinite(r)) return false;
  s.L = d / r;
  s.distance = r;
  return true;
}

struct PointLight {
  static constexpr const char* kType = "point";
  static constexpr bool kExtended = false;
  Imath::V3f position{0, 0, 0};
  Attenuation attenuation;

  int sampleCount() const { return 1; }
  bool sample(const Imath::V3f& P, int, float, float, LightSample& s) const {
    if (!towardsPoint(position, P, s)) return false;
    s.factor = attenuation.at(s.distance);
    return true;
  }
  bool canReach(const Imath::V3f&, const Imath::V3f&) const { return true; }
  bool fadesWithDistance() const { return true; }

  static std::vector<std::string> keys();
  static PointLight parse(const ObjectReader& r, PartContext& ctx, Spectrum& intensity);
  std::string describe() const;
};

}  // namespace spectral
