// The "attenuation" key of the lights that have an f(r) (point, spot, goniometric).
#pragma once
#include "attenuation.h"
#include "light_parsing.h"

namespace spectral {

// [c0, c1, c2], each ≥ 0 and not all 0; the default [0, 0, 1] when the key is absent.
Attenuation parseAttenuation(const ObjectReader& r);

}  // namespace spectral
