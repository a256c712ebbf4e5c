// Distance attenuation of a light (spectral/models/README.md, "Attenuation"):
//   f(r) = 1 / (c0·r² + c1·r + c2),
// the default [0, 0, 1] is none. A denominator ≤ 0 (only reachable with c2 = 0 at r = 0) gives 0.
#pragma once
#include <array>

namespace spectral {

struct Attenuation {
  std::array<float, 3> c{0.0f, 0.0f, 1.0f};  // c0 (r²), c1 (r), c2 (constant)

  float at(float r) const {
    const float d = c[0] * r * r + c[1] * r + c[2];
    return d > 0.0f ? 1.0f / d : 0.0f;
  }
};

}  // namespace spectral
