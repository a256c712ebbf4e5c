#include "pov_attenuation.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace spectral::compare {

Fade mapAttenuation(const std::array<float, 3>& a) {
  const double c0 = a[0], c1 = a[1], c2 = a[2];
  Fade f;
  if (c0 == 0 && c1 == 0) {
    f.colourScale = 1.0 / c2;
    f.note = c2 == 1 ? "no attenuation" : "constant 1/c2 folded into the colour";
    return f;
  }
  if (c1 == 0) {
    // 1/(c0·r² + c2) = (1/(2·c2)) · 2/(1 + (r/D)²) with D² = c2/c0. With c2 = 0 POV-Ray has
    // no pure inverse square (fade_distance 0 disables fading), so D is made tiny: the
    // relative error is (D/r)², below 1e-12 for D = 1e-6 and r > 1.
    const double d2 = c2 > 0 ? c2 / c0 : 1e-12;
    f.colourScale = 1.0 / (2.0 * (c2 > 0 ? c2 : c0 * d2));
    f.sdl = fmt::format("  fade_distance {:.7g}\n  fade_power 2\n", std::sqrt(d2));
    f.note = c2 > 0 ? "fade_power 2, fade_distance √(c2/c0): the same function"
                    : "fade_power 2 with fade_distance 1e-6: 1/r² to a relative 1e-12 for r > 1";
    return f;
  }
  if (c0 == 0 && c2 == 0) {
    const double d = 1e-6;
    f.colourScale = 1.0 / (2.0 * c1 * d);
    f.sdl = fmt::format("  fade_distance {:.7g}\n  fade_power 1\n", d);
    f.note = "fade_power 1 with fade_distance 1e-6: 1/r to a relative 1e-6 for r > 1";
    return f;
  }
  // c0·r² + c1·r + c2 with a linear term: POV-Ray's fade has no such form. Match the value
  // and the slope of the falloff at r = 1 with fade_power 2 as a best effort.
  f.level = Fidelity::Approximate;
  const double s = c0 + c1 + c2;
  const double d2 = std::max(1e-12, c2 + 0.5 * c1) / std::max(1e-12, c0 + 0.5 * c1);
  f.colourScale = (1.0 + 1.0 / d2) / (2.0 * s);
  f.sdl = fmt::format("  fade_distance {:.7g}\n  fade_power 2\n", std::sqrt(d2));
  f.note = "no POV-Ray form for 1/(c0·r² + c1·r + c2) with c1 ≠ 0; fade_power 2 fitted at r = 1";
  return f;
}

}  // namespace spectral::compare
