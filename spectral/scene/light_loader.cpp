// The "lights" entries (FORMAT.md, "Lights"): the type's name picks one alternative of
// LightParams (spectral/models/lights/light.h), whose own keys() and parse() read the rest.
#include <fmt/format.h>

#include <algorithm>

#include "json_locator.h"
#include "part_parsers.h"

namespace spectral {

namespace {

template <size_t I = 0>
void typeNames(std::vector<std::string>& out) {
  if constexpr (I < std::variant_size_v<LightParams>) {
    out.emplace_back(std::variant_alternative_t<I, LightParams>::kType);
    typeNames<I + 1>(out);
  }
}

template <size_t I = 0>
void everyKey(std::vector<std::string>& out) {
  if constexpr (I < std::variant_size_v<LightParams>) {
    for (const std::string& k : std::variant_alternative_t<I, LightParams>::keys())
      if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
    everyKey<I + 1>(out);
  }
}

// Parses alternative `index` of LightParams into l.
template <size_t I = 0>
void parseParams(size_t index, const Json& j, const std::string& p, PartContext& ctx, Light& l) {
  if constexpr (I < std::variant_size_v<LightParams>) {
    if (index != I) return parseParams<I + 1>(index, j, p, ctx, l);
    using T = std::variant_alternative_t<I, LightParams>;
    std::vector<std::string> keys{"type", "name"};
    for (const std::string& k : T::keys()) keys.push_back(k);
    const ObjectReader r(j, p, fmt::format("a {} light", T::kType), keys);
    if (const auto* v = r.find("name")) l.name = readString(*v, r.path("name"));
    if (const auto* g = r.find("opengl")) {
      const ObjectReader o(*g, r.path("opengl"), "the OpenGL light colours", {"ambient", "diffuse", "specular"});
      if (const auto* v = o.find("ambient")) l.opengl.ambient = ctx.spectra.parse(*v, o.path("ambient"), RgbSpectrumKind::Illuminant);
      if (const auto* v = o.find("diffuse")) l.opengl.diffuse = ctx.spectra.parse(*v, o.path("diffuse"), RgbSpectrumKind::Illuminant);
      if (const auto* v = o.find("specular"))
        l.opengl.specular = ctx.spectra.parse(*v, o.path("specular"), RgbSpectrumKind::Illuminant);
    }
    l.params = T::parse(r, ctx, l.intensity);
  }
}

}  // namespace

Light parseLight(const Json& j, const std::string& p, size_t index, PartContext& ctx) {
  std::vector<std::string> types;
  typeNames(types);
  if (!j.is_object()) failAt(p, fmt::format("expected a light (an object with a \"type\"), found {}", describeJson(j)));
  if (!j.contains("type")) {
    // Let a misspelt "type" key get its suggestion rather than a bare "missing".
    std::vector<std::string> keys{"type", "name"};
    everyKey(keys);
    (void)ObjectReader(j, p, "a light", keys);
    failAt(p, fmt::format("missing key 'type' in a light; expected one of: {}", fmt::join(types, ", ")));
  }
  Light l;
  l.name = fmt::format("lights[{}]", index);
  parseParams(readChoice(j["type"], jsonPointerAppend(p, "type"), types), j, p, ctx, l);
  return l;
}

}  // namespace spectral
