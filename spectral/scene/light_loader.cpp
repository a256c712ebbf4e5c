// The "lights" entries (FORMAT.md, "Lights"): ambient, point, directional, spot, goniometric
// (IES LM-63 file or inline type C table) and area (quad or disc) lights.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "../io/ies_file.h"
#include "json_locator.h"
#include "scene_parts.h"

namespace spectral {

namespace {

const std::vector<std::string> kLightTypes{"ambient", "point", "directional", "spot", "goniometric", "area"};

std::array<float, 3> readAttenuation(const Json& j, const std::string& p) {
  if (!j.is_array() || j.size() != 3)
    failAt(p, fmt::format("expected [c0, c1, c2] of f(r) = 1/(c0·r² + c1·r + c2), found {}", describeJson(j)));
  std::array<float, 3> a{};
  for (size_t i = 0; i < 3; ++i) a[i] = readNonNegative(j[i], jsonPointerAppend(p, i));
  if (a[0] == 0.0f && a[1] == 0.0f && a[2] == 0.0f)
    failAt(p, "attenuation [0, 0, 0] divides by zero; expected at least one positive coefficient ([0, 0, 1] is none)");
  return a;
}

std::vector<double> readNumbers(const Json& j, const std::string& p, const char* what) {
  if (!j.is_array() || j.empty()) failAt(p, fmt::format("expected an array of {}, found {}", what, describeJson(j)));
  std::vector<double> v;
  for (size_t i = 0; i < j.size(); ++i) v.push_back(readNumber(j[i], jsonPointerAppend(p, i)));
  return v;
}

// {"vertical": [γ...], "horizontal": [C...], "values": [[per γ] per C]}
GoniometricTable inlineTable(const Json& j, const std::string& p, double scale) {
  const ObjectReader r(j, p, "a goniometric table", {"vertical", "horizontal", "values"});
  const std::vector<double> v = readNumbers(r.require("vertical"), r.path("vertical"), "vertical angles γ in degrees");
  const std::vector<double> h = readNumbers(r.require("horizontal"), r.path("horizontal"), "horizontal angles C in degrees");
  const std::string vp = r.path("values");
  const Json& vals = r.require("values");
  if (!vals.is_array() || vals.size() != h.size())
    failAt(vp, fmt::format("expected one row of values per horizontal angle ({}), found {}", h.size(), describeJson(vals)));
  std::vector<double> flat;
  for (size_t i = 0; i < vals.size(); ++i) {
    const std::string rp = jsonPointerAppend(vp, i);
    if (!vals[i].is_array() || vals[i].size() != v.size())
      failAt(rp, fmt::format("expected one value per vertical angle ({}), found {}", v.size(), describeJson(vals[i])));
    for (size_t k = 0; k < v.size(); ++k) flat.push_back(readNumber(vals[i][k], jsonPointerAppend(rp, k)));
  }
  try {
    return makeTypeCTable(v, h, flat, scale, "inline table");
  } catch (const GoniometricTableError& e) {
    using Part = GoniometricTableError::Part;
    std::string where = vp;
    if (e.part() == Part::Vertical) where = jsonPointerAppend(r.path("vertical"), e.index());
    else if (e.part() == Part::Horizontal) where = jsonPointerAppend(r.path("horizontal"), e.index());
    else if (e.index() < flat.size())
      where = jsonPointerAppend(jsonPointerAppend(vp, e.index() / v.size()), e.index() % v.size());
    failAt(where, e.what());
  }
}

}  // namespace

Light parseLight(const Json& j, const std::string& p, size_t index, PartContext& ctx) {
  if (!j.is_object()) failAt(p, fmt::format("expected a light (an object with a \"type\"), found {}", describeJson(j)));
  if (!j.contains("type")) {
    // Let a misspelt "type" key get its suggestion rather than a bare "missing".
    (void)ObjectReader(j, p, "a light",
                       {"type", "name", "Ea", "I", "M", "position", "direction", "attenuation", "exponent", "angle", "ies",
                        "table", "multiplier", "reference", "shape", "corner", "edge1", "edge2", "center", "normal",
                        "radius", "samples", "two_sided", "opengl"});
    failAt(p, fmt::format("missing key 'type' in a light; expected one of: {}", fmt::join(kLightTypes, ", ")));
  }
  Light l;
  l.type = static_cast<LightType>(readChoice(j["type"], jsonPointerAppend(p, "type"), kLightTypes));
  l.name = fmt::format("lights[{}]", index);
  std::vector<std::string> keys{"type", "name"};
  switch (l.type) {
    case LightType::Ambient: keys.insert(keys.end(), {"Ea"}); break;
    case LightType::Point: keys.insert(keys.end(), {"position", "I", "attenuation", "opengl"}); break;
    case LightType::Directional: keys.insert(keys.end(), {"direction", "I", "opengl"}); break;
    case LightType::Spot:
      keys.insert(keys.end(), {"position", "direction", "I", "exponent", "angle", "attenuation", "opengl"});
      break;
    case LightType::Goniometric:
      keys.insert(keys.end(),
                  {"position", "direction", "reference", "I", "ies", "table", "multiplier", "attenuation", "opengl"});
      break;
    case LightType::Area:
      keys.insert(keys.end(), {"shape", "corner", "edge1", "edge2", "center", "normal", "radius", "M", "samples",
                               "two_sided", "opengl"});
      break;
  }
  const ObjectReader r(j, p, fmt::format("a {} light", kLightTypes[static_cast<size_t>(l.type)]), keys);
  if (const auto* v = r.find("name")) l.name = readString(*v, r.path("name"));
  if (l.type == LightType::Ambient) {
    l.intensity = ctx.spectra.parse(r.require("Ea"), r.path("Ea"), RgbSpectrumKind::Illuminant);
    return l;
  }

  if (const auto* g = r.find("opengl")) {
    const ObjectReader o(*g, r.path("opengl"), "the OpenGL light colours", {"ambient", "diffuse", "specular"});
    if (const auto* v = o.find("ambient")) l.glAmbient = ctx.spectra.parse(*v, o.path("ambient"), RgbSpectrumKind::Illuminant);
    if (const auto* v = o.find("diffuse")) l.glDiffuse = ctx.spectra.parse(*v, o.path("diffuse"), RgbSpectrumKind::Illuminant);
    if (const auto* v = o.find("specular"))
      l.glSpecular = ctx.spectra.parse(*v, o.path("specular"), RgbSpectrumKind::Illuminant);
  }
  if (const auto* v = r.find("attenuation")) l.attenuation = readAttenuation(*v, r.path("attenuation"));

  switch (l.type) {
    case LightType::Ambient: break;
    case LightType::Point:
      l.intensity = ctx.spectra.parse(r.require("I"), r.path("I"), RgbSpectrumKind::Illuminant);
      l.position = readVec3(r.require("position"), r.path("position"));
      break;
    case LightType::Directional:
      l.intensity = ctx.spectra.parse(r.require("I"), r.path("I"), RgbSpectrumKind::Illuminant);
      l.direction = readDirection(r.require("direction"), r.path("direction"));
      break;
    case LightType::Spot: {
      l.intensity = ctx.spectra.parse(r.require("I"), r.path("I"), RgbSpectrumKind::Illuminant);
      l.position = readVec3(r.require("position"), r.path("position"));
      l.direction = readDirection(r.require("direction"), r.path("direction"));
      if (const auto* v = r.find("exponent")) l.spotExponent = readNonNegative(*v, r.path("exponent"));
      l.spotAngleDeg = readFloat(r.require("angle"), r.path("angle"));
      if (!(l.spotAngleDeg > 0.0f && l.spotAngleDeg <= 180.0f))
        failAt(r.path("angle"), fmt::format("expected the cone angle α in degrees, 0 < α ≤ 180, found {}", r.require("angle").dump()));
      break;
    }
    case LightType::Goniometric: {
      l.intensity = Spectrum::constant(1.0f);
      if (const auto* v = r.find("I")) l.intensity = ctx.spectra.parse(*v, r.path("I"), RgbSpectrumKind::Illuminant);
      l.position = readVec3(r.require("position"), r.path("position"));
      l.direction = Vec3(0, -1, 0);  // γ = 0°: the nadir, as a luminaire hangs
      if (const auto* v = r.find("direction")) l.direction = readDirection(*v, r.path("direction"));
      Vec3 ref = std::fabs(l.direction.x) < 0.9f ? Vec3(1, 0, 0) : Vec3(0, 0, 1);
      if (const auto* v = r.find("reference")) ref = readDirection(*v, r.path("reference"));
      ref = ref - ref.dot(l.direction) * l.direction;
      if (!(ref.length() > 1e-3f))
        failAt(r.path("reference"), "the reference direction (C = 0°) must not be parallel to the light's axis");
      l.reference = ref.normalized();
      double multiplier = 1.0;
      if (const auto* v = r.find("multiplier")) multiplier = readNonNegative(*v, r.path("multiplier"));
      const bool hasIes = r.has("ies"), hasTable = r.has("table");
      if (hasIes == hasTable)
        failAt(hasIes ? r.path("table") : p, "a goniometric light takes its distribution from exactly one of \"ies\" (an IES "
                                             "LM-63 file) or \"table\" (an inline type C table)",
               hasIes);
      if (hasIes) {
        const std::string rel = readString(r.require("ies"), r.path("ies"));
        const std::string path = (std::filesystem::path(ctx.baseDir) / rel).string();
        try {
          const IesFile f = loadIes(path);
          GoniometricTable t = makeTypeCTable(f.vertical, f.horizontal, f.candela, f.intensityScale() * multiplier, path);
          l.goniometric = std::make_shared<const GoniometricTable>(std::move(t));
        } catch (const std::exception& e) {
          failAt(r.path("ies"), e.what());
        }
      } else {
        l.goniometric = std::make_shared<const GoniometricTable>(inlineTable(r.require("table"), r.path("table"), multiplier));
      }
      break;
    }
    case LightType::Area: {
      l.intensity = ctx.spectra.parse(r.require("M"), r.path("M"), RgbSpectrumKind::Illuminant);
      l.areaShape = AreaLightShape::Quad;
      if (const auto* v = r.find("shape"))
        l.areaShape = readChoice(*v, r.path("shape"), {"quad", "disc"}) == 0 ? AreaLightShape::Quad : AreaLightShape::Disc;
      const std::vector<std::string> quadKeys{"corner", "edge1", "edge2"}, discKeys{"center", "normal", "radius"};
      for (const auto& k : l.areaShape == AreaLightShape::Quad ? discKeys : quadKeys)
        if (r.has(k))
          failAt(r.path(k), fmt::format("'{}' belongs to a {} area light; this one is a {}", k,
                                        l.areaShape == AreaLightShape::Quad ? "disc" : "quad",
                                        l.areaShape == AreaLightShape::Quad ? "quad" : "disc"),
                 true);
      if (l.areaShape == AreaLightShape::Quad) {
        l.corner = readVec3(r.require("corner"), r.path("corner"));
        l.edge1 = readVec3(r.require("edge1"), r.path("edge1"));
        l.edge2 = readVec3(r.require("edge2"), r.path("edge2"));
        if (!(l.edge1.cross(l.edge2).length() > 0.0f))
          failAt(r.path("edge2"), "the quad's edges are parallel or of zero length; expected a quad of non-zero area");
        l.position = l.corner + 0.5f * (l.edge1 + l.edge2);
        l.direction = l.edge1.cross(l.edge2).normalized();
      } else {
        l.position = readVec3(r.require("center"), r.path("center"));
        l.direction = readDirection(r.require("normal"), r.path("normal"));
        l.radius = readPositive(r.require("radius"), r.path("radius"));
      }
      if (const auto* v = r.find("samples")) l.samples = static_cast<int>(readInteger(*v, r.path("samples"), 1, 4096));
      if (const auto* v = r.find("two_sided")) l.twoSided = readBool(*v, r.path("two_sided"));
      break;
    }
  }
  return l;
}

}  // namespace spectral
