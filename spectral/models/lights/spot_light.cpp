#include "spot_light.h"

#include <fmt/format.h>

#include "../../scene/json_reader.h"
#include "../../scene/part_parsers.h"
#include "attenuation_parsing.h"

namespace spectral {

std::vector<std::string> SpotLight::keys() {
  return {"position", "direction", "I", "exponent", "angle", "attenuation", "opengl"};
}

SpotLight SpotLight::parse(const ObjectReader& r, PartContext& ctx, Spectrum& intensity) {
  SpotLight l;
  l.attenuation = parseAttenuation(r);
  intensity = ctx.spectra.parse(r.require("I"), r.path("I"), RgbSpectrumKind::Illuminant);
  l.position = readVec3(r.require("position"), r.path("position"));
  l.direction = readDirection(r.require("direction"), r.path("direction"));
  if (const auto* v = r.find("exponent")) l.exponent = readNonNegative(*v, r.path("exponent"));
  l.angleDeg = readFloat(r.require("angle"), r.path("angle"));
  if (!(l.angleDeg > 0.0f && l.angleDeg <= 180.0f))
    failAt(r.path("angle"), fmt::format("expected the cone angle α in degrees, 0 < α ≤ 180, found {}", r.require("angle").dump()));
  return l;
}

std::string SpotLight::describe() const { return fmt::format(", α = {}°, c_s = {}", angleDeg, exponent); }

}  // namespace spectral
