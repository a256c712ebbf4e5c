// One sample of what reaches a surface point P from a light (spectral/models/README.md, "Light
// sources"): the direction towards the light, the distance, and the factor that scales the
// light's spectra there. Every light type produces these; every integrator consumes them.
#pragma once
#include <Imath/ImathVec.h>

namespace spectral {

struct LightSample {
  Imath::V3f L{0, 0, 1};  // unit, from P towards the light (sample)
  float distance = 0.0f;  // r; +∞ for a directional light
  float factor = 0.0f;    // scales the light's spectra at P; 0: nothing of it reaches P this way
};

}  // namespace spectral
