#include "attenuation_parsing.h"

#include <fmt/format.h>

#include "../../scene/json_locator.h"
#include "../../scene/json_reader.h"

namespace spectral {

Attenuation parseAttenuation(const ObjectReader& r) {
  Attenuation a;
  const Json* j = r.find("attenuation");
  if (!j) return a;
  const std::string p = r.path("attenuation");
  if (!j->is_array() || j->size() != 3)
    failAt(p, fmt::format("expected [c0, c1, c2] of f(r) = 1/(c0·r² + c1·r + c2), found {}", describeJson(*j)));
  for (size_t i = 0; i < 3; ++i) a.c[i] = readNonNegative((*j)[i], jsonPointerAppend(p, i));
  if (a.c[0] == 0.0f && a.c[1] == 0.0f && a.c[2] == 0.0f)
    failAt(p, "attenuation [0, 0, 0] divides by zero; expected at least one positive coefficient ([0, 0, 1] is none)");
  return a;
}

}  // namespace spectral
