// Goniometric light (spectral/models/README.md, "Goniometric light"): a point light whose
// intensity is I_Lq(λ)·T(γ, C), T a type C table (IES LM-63 file or inline, goniometric.h):
// factor f(r)·T(γ, C) for the direction from the light to P. `direction` is the table's axis
// (γ = 0°), `reference` its C = 0° half-plane (perpendicular to the axis); C = 90° lies along
// direction × reference. Scene file: {"type": "goniometric", "position", "direction",
// "reference", "I", "ies" | "table", "multiplier", "attenuation"}.
#pragma once
#include <Imath/ImathVec.h>

#include <memory>

#include "../../core/goniometric_table.h"
#include "../goniometric.h"
#include "attenuation.h"
#include "light_parsing.h"
#include "light_sample.h"
#include "point_light.h"

namespace spectral {

struct GoniometricLight {
  static constexpr const char* kType = "goniometric";
  static constexpr bool kExtended = false;
  Imath::V3f position{0, 0, 0};
  Imath::V3f direction{0, -1, 0};  // γ = 0°: the nadir, as a luminaire hangs
  Imath::V3f reference{1, 0, 0};   // C = 0°
  std::shared_ptr<const GoniometricTable> table;
  Attenuation attenuation;

  int sampleCount() const { return 1; }
  bool sample(const Imath::V3f& P, int, float, float, LightSample& s) const {
    if (!towardsPoint(position, P, s)) return false;
    s.factor = attenuation.at(s.distance);
    if (!table) {
      s.factor = 0.0f;
      return true;
    }
    float gamma = 0.0f, c = 0.0f;
    goniometricAngles(-s.L, direction, reference, gamma, c);
    s.factor *= goniometricValue(*table, gamma, c);
    return true;
  }
  bool canReach(const Imath::V3f&, const Imath::V3f&) const { return true; }
  bool fadesWithDistance() const { return true; }

  static std::vector<std::string> keys();
  static GoniometricLight parse(const ObjectReader& r, PartContext& ctx, Spectrum& intensity);
  std::string describe() const;
};

}  // namespace spectral
