// Directional light (spectral/models/README.md, "Directional light"): parallel light of
// intensity I_Lq(λ) travelling along `direction`, from infinitely far away: f(∞) = 1 and
// L = −direction at every point. Scene file: {"type": "directional", "direction", "I"}.
#pragma once
#include <Imath/ImathVec.h>

#include <limits>

#include "light_parsing.h"
#include "light_sample.h"

namespace spectral {

struct DirectionalLight {
  static constexpr const char* kType = "directional";
  static constexpr bool kExtended = false;
  Imath::V3f direction{0, -1, 0};  // the direction the light travels

  int sampleCount() const { return 1; }
  bool sample(const Imath::V3f&, int, float, float, LightSample& s) const {
    const float len = direction.length();
    if (!(len > 0.0f)) return false;
    s.L = -direction / len;
    s.distance = std::numeric_limits<float>::infinity();
    s.factor = 1.0f;
    return true;
  }
  bool canReach(const Imath::V3f&, const Imath::V3f&) const { return true; }
  bool fadesWithDistance() const { return false; }

  static std::vector<std::string> keys();
  static DirectionalLight parse(const ObjectReader& r, PartContext& ctx, Spectrum& intensity);
  std::string describe() const;
};

}  // namespace spectral
