// Ambient light (spectral/models/README.md, "Ambient light"): an irradiance E_a(λ) that reaches
// every point from no direction; the local models turn it into k_a(λ)·E_a(λ) (ambient.h).
// Scene file: {"type": "ambient", "Ea": spectrum}. It has no samples and no shadow rays.
#pragma once
#include <Imath/ImathVec.h>

#include "light_parsing.h"
#include "light_sample.h"

namespace spectral {

struct AmbientLight {
  static constexpr const char* kType = "ambient";
  static constexpr bool kExtended = false;  // no area: its samples need no jitter

  int sampleCount() const { return 0; }
  bool sample(const Imath::V3f&, int, float, float, LightSample&) const { return false; }
  bool canReach(const Imath::V3f&, const Imath::V3f&) const { return false; }
  bool fadesWithDistance() const { return false; }

  static std::vector<std::string> keys();
  static AmbientLight parse(const ObjectReader& r, PartContext& ctx, Spectrum& intensity);
  std::string describe() const;
};

}  // namespace spectral
