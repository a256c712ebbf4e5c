// f(r) = 1/(c0·r² + c1·r + c2) as POV-Ray's light fade, 2/(1 + (r/D)^p) (or none): exact for
// the forms POV-Ray has, a stated approximation for the others.
#pragma once
#include <array>
#include <string>

#include "fidelity.h"

namespace spectral::compare {

struct Fade {
  double colourScale = 1.0;  // multiplies the light's colour
  std::string sdl;           // fade_distance / fade_power lines, or empty
  Fidelity level = Fidelity::Exact;
  std::string note;
};

Fade mapAttenuation(const std::array<float, 3>& c);

}  // namespace spectral::compare
