#include "directional_light.h"

#include "../../scene/json_reader.h"
#include "../../scene/part_parsers.h"

namespace spectral {

std::vector<std::string> DirectionalLight::keys() { return {"direction", "I", "opengl"}; }

DirectionalLight DirectionalLight::parse(const ObjectReader& r, PartContext& ctx, Spectrum& intensity) {
  DirectionalLight l;
  intensity = ctx.spectra.parse(r.require("I"), r.path("I"), RgbSpectrumKind::Illuminant);
  l.direction = readDirection(r.require("direction"), r.path("direction"));
  return l;
}

std::string DirectionalLight::describe() const { return ""; }

}  // namespace spectral
