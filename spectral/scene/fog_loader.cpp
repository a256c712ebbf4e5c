// The top-level "fog" block (FORMAT.md, "Fog"): colour I_N(λ), near and far distances, k_min, k_max.
#include <fmt/format.h>

#include "part_parsers.h"

namespace spectral {

Fog parseFog(const Json& j, const std::string& p, PartContext& ctx) {
  const ObjectReader r(j, p, "the fog", {"color", "near", "far", "k_min", "k_max"});
  Fog f;
  f.color = ctx.spectra.parse(r.require("color"), r.path("color"), RgbSpectrumKind::Illuminant);
  f.nearDistance = readNonNegative(r.require("near"), r.path("near"));
  f.farDistance = readNonNegative(r.require("far"), r.path("far"));
  if (!(f.farDistance >= f.nearDistance))
    failAt(r.path("far"), fmt::format("the far distance must not be less than the near distance ({}), found {}",
                                      f.nearDistance, f.farDistance));
  if (const auto* v = r.find("k_min")) f.kMin = readNonNegative(*v, r.path("k_min"));
  if (const auto* v = r.find("k_max")) f.kMax = readNonNegative(*v, r.path("k_max"));
  if (f.kMax > 1.0f) failAt(r.path("k_max"), fmt::format("expected 0 ≤ k_max ≤ 1, found {}", f.kMax));
  if (f.kMin > f.kMax)
    failAt(r.has("k_min") ? r.path("k_min") : p,
           fmt::format("k falls from k_max to k_min with distance: expected k_min ≤ k_max, found {} > {}", f.kMin, f.kMax));
  return f;
}

}  // namespace spectral
