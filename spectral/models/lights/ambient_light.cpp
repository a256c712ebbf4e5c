#include "ambient_light.h"

#include "../../scene/json_reader.h"
#include "../../scene/part_parsers.h"

namespace spectral {

std::vector<std::string> AmbientLight::keys() { return {"Ea"}; }

AmbientLight AmbientLight::parse(const ObjectReader& r, PartContext& ctx, Spectrum& intensity) {
  intensity = ctx.spectra.parse(r.require("Ea"), r.path("Ea"), RgbSpectrumKind::Illuminant);
  return {};
}

std::string AmbientLight::describe() const { return ""; }

}  // namespace spectral
