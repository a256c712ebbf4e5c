#include "area_light.h"

#include <fmt/format.h>

#include "../../scene/json_reader.h"
#include "../../scene/part_parsers.h"

namespace spectral {

std::vector<std::string> AreaLight::keys() {
  return {"shape", "corner", "edge1", "edge2", "center", "normal", "radius", "M", "samples", "two_sided", "opengl"};
}

AreaLight AreaLight::parse(const ObjectReader& r, PartContext& ctx, Spectrum& intensity) {
  AreaLight l;
  intensity = ctx.spectra.parse(r.require("M"), r.path("M"), RgbSpectrumKind::Illuminant);
  bool quad = true;
  if (const auto* v = r.find("shape")) quad = readChoice(*v, r.path("shape"), {"quad", "disc"}) == 0;
  const std::vector<std::string> quadKeys{"corner", "edge1", "edge2"}, discKeys{"center", "normal", "radius"};
  for (const auto& k : quad ? discKeys : quadKeys)
    if (r.has(k))
      failAt(r.path(k),
             fmt::format("'{}' belongs to a {} area light; this one is a {}", k, quad ? "disc" : "quad", quad ? "quad" : "disc"),
             true);
  if (quad) {
    QuadEmitter q;
    q.corner = readVec3(r.require("corner"), r.path("corner"));
    q.edge1 = readVec3(r.require("edge1"), r.path("edge1"));
    q.edge2 = readVec3(r.require("edge2"), r.path("edge2"));
    if (!(q.edge1.cross(q.edge2).length() > 0.0f))
      failAt(r.path("edge2"), "the quad's edges are parallel or of zero length; expected a quad of non-zero area");
    l.emitter = q;
  } else {
    DiscEmitter d;
    d.position = readVec3(r.require("center"), r.path("center"));
    d.direction = readDirection(r.require("normal"), r.path("normal"));
    d.radius = readPositive(r.require("radius"), r.path("radius"));
    l.emitter = d;
  }
  if (const auto* v = r.find("samples")) l.samples = static_cast<int>(readInteger(*v, r.path("samples"), 1, 4096));
  if (const auto* v = r.find("two_sided")) l.twoSided = readBool(*v, r.path("two_sided"));
  return l;
}

std::string AreaLight::describe() const {
  const AreaLightGrid g = grid();
  return fmt::format(", {} {} samples ({} × {})", std::holds_alternative<QuadEmitter>(emitter) ? "quad" : "disc", g.count(),
                     g.cols, g.rows);
}

}  // namespace spectral
