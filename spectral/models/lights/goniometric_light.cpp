#include "goniometric_light.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "../../io/ies_file.h"
#include "../../scene/json_locator.h"
#include "../../scene/json_reader.h"
#include "../../scene/part_parsers.h"
#include "attenuation_parsing.h"

namespace spectral {

namespace {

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

std::vector<std::string> GoniometricLight::keys() {
  return {"position", "direction", "reference", "I", "ies", "table", "multiplier", "attenuation", "opengl"};
}

GoniometricLight GoniometricLight::parse(const ObjectReader& r, PartContext& ctx, Spectrum& intensity) {
  GoniometricLight l;
  l.attenuation = parseAttenuation(r);
  intensity = Spectrum::constant(1.0f);
  if (const auto* v = r.find("I")) intensity = ctx.spectra.parse(*v, r.path("I"), RgbSpectrumKind::Illuminant);
  l.position = readVec3(r.require("position"), r.path("position"));
  if (const auto* v = r.find("direction")) l.direction = readDirection(*v, r.path("direction"));
  Imath::V3f ref = std::fabs(l.direction.x) < 0.9f ? Imath::V3f(1, 0, 0) : Imath::V3f(0, 0, 1);
  if (const auto* v = r.find("reference")) ref = readDirection(*v, r.path("reference"));
  ref = ref - ref.dot(l.direction) * l.direction;
  if (!(ref.length() > 1e-3f))
    failAt(r.path("reference"), "the reference direction (C = 0°) must not be parallel to the light's axis");
  l.reference = ref.normalized();
  double multiplier = 1.0;
  if (const auto* v = r.find("multiplier")) multiplier = readNonNegative(*v, r.path("multiplier"));
  const bool hasIes = r.has("ies"), hasTable = r.has("table");
  if (hasIes == hasTable)
    failAt(hasIes ? r.path("table") : r.pointer(),
           "a goniometric light takes its distribution from exactly one of \"ies\" (an IES "
           "LM-63 file) or \"table\" (an inline type C table)",
           hasIes);
  if (hasIes) {
    const std::string rel = readString(r.require("ies"), r.path("ies"));
    const std::string path = (std::filesystem::path(ctx.baseDir) / rel).string();
    try {
      const IesFile f = loadIes(path);
      GoniometricTable t = makeTypeCTable(f.vertical, f.horizontal, f.candela, f.intensityScale() * multiplier, path);
      l.table = std::make_shared<const GoniometricTable>(std::move(t));
    } catch (const std::exception& e) {
      failAt(r.path("ies"), e.what());
    }
  } else {
    l.table = std::make_shared<const GoniometricTable>(inlineTable(r.require("table"), r.path("table"), multiplier));
  }
  return l;
}

std::string GoniometricLight::describe() const {
  return fmt::format(", table {} ({} × {} angles, peak {})", table ? table->source : "?", table ? table->vertical.size() : 0,
                     table ? table->horizontal.size() : 0, table ? table->maxValue : 0.0f);
}

}  // namespace spectral
