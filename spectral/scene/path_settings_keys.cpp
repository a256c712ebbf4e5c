#include "path_settings_keys.h"

#include <fmt/format.h>

#include "json_locator.h"
#include "scene_loader.h"

namespace spectral {

void parsePathRenderKeys(const ObjectReader& r, RenderSettings& rs) {
  const auto* v = r.find("path");
  if (!v) return;
  const std::string p = r.path("path");
  const ObjectReader pr(*v, p, "the path tracer's settings", {"preset", "roulette_depth"});
  if (const auto* s = pr.find("preset")) {
    rs.path.preset = readChoice(*s, pr.path("preset"), {"default", "reference"}) == 1 ? PathPreset::Reference : PathPreset::Default;
    if (rs.path.preset == PathPreset::Reference) {
      if (!r.find("spp")) rs.spp = kPathReferenceSpp;
      if (!r.find("max_depth")) rs.maxDepth = kPathReferenceMaxDepth;
      if (!r.find("wavelengths")) rs.wavelengths = kPathReferenceWavelengths;
      rs.path.rouletteDepth = kPathReferenceRouletteDepth;
    }
  }
  if (const auto* s = pr.find("roulette_depth"))
    rs.path.rouletteDepth = static_cast<int>(readInteger(*s, pr.path("roulette_depth"), 0, kMaxRenderDepth));
}

}  // namespace spectral
