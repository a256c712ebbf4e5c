#include "point_light.h"

#include "../../scene/json_reader.h"
#include "../../scene/part_parsers.h"
#include "attenuation_parsing.h"

namespace spectral {

std::vector<std::string> PointLight::keys() { return {"position", "I", "attenuation", "opengl"}; }

PointLight PointLight::parse(const ObjectReader& r, PartContext& ctx, Spectrum& intensity) {
  PointLight l;
  l.attenuation = parseAttenuation(r);
  intensity = ctx.spectra.parse(r.require("I"), r.path("I"), RgbSpectrumKind::Illuminant);
  l.position = readVec3(r.require("position"), r.path("position"));
  return l;
}

std::string PointLight::describe() const { return ""; }

}  // namespace spectral
