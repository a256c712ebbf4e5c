#include <fmt/format.h>

#include "render_algorithm_keys.h"
#include "json_locator.h"
#include "path_settings_keys.h"

namespace spectral {

namespace {

// In GlobalAlgorithm's order (global_settings.h).
const std::vector<std::string> kAlgorithms{"local", "whitted", "hall", "flat", "gouraud", "phong", "fast-phong", "path", "radiosity"};
const std::vector<std::string> kFilters{"box", "gaussian", "mitchell"};

// Filter radii are limited so that a typo cannot make every sample touch the whole image.
constexpr float kMaxFilterRadius = 16.0f;

PixelFilterSpec filterSpec(const Json& j, const std::string& p) {
  if (j.is_string()) {
    switch (readChoice(j, p, kFilters)) {
      case 1: return PixelFilterSpec::gaussian();
      case 2: return PixelFilterSpec::mitchell();
      default: return PixelFilterSpec::box();
    }
  }
  if (!j.is_object())
    failAt(p, fmt::format("expected a filter name (box, gaussian, mitchell) or an object {{\"type\": ..., \"radius\": ...}}, "
                          "found {}",
                          describeJson(j)));
  if (!j.contains("type")) {
    (void)ObjectReader(j, p, "a filter", {"type", "radius", "sigma", "b", "c"});
    failAt(p, "missing key 'type' in a filter; expected one of: box, gaussian, mitchell");
  }
  const size_t type = readChoice(j["type"], jsonPointerAppend(p, "type"), kFilters);
  std::vector<std::string> keys{"type", "radius"};
  if (type == 1) keys.push_back("sigma");
  if (type == 2) keys.insert(keys.end(), {"b", "c"});
  const ObjectReader r(j, p, fmt::format("a {} filter", kFilters[type]), keys);
  PixelFilterSpec f = type == 1 ? PixelFilterSpec::gaussian() : type == 2 ? PixelFilterSpec::mitchell() : PixelFilterSpec::box();
  if (const auto* v = r.find("radius")) {
    f.radius = readPositive(*v, r.path("radius"));
    if (f.radius > kMaxFilterRadius)
      failAt(r.path("radius"), fmt::format("expected a filter radius in pixels, 0 < r ≤ {}, found {}", kMaxFilterRadius, f.radius));
  }
  if (const auto* v = r.find("sigma")) f.sigma = readPositive(*v, r.path("sigma"));
  if (const auto* v = r.find("b")) f.b = readFloat(*v, r.path("b"));
  if (const auto* v = r.find("c")) f.c = readFloat(*v, r.path("c"));
  return f;
}

// The upper bound of the tessellation counts (raster_settings.h): a typo cannot ask for
// billions of triangles.
constexpr long long kMaxTessellation = 4096;

// render.tessellation: {"sphere", "plane", "quad", "normals", "plane_far"}, each optional.
TessellationOptions tessellationOptions(const Json& j, const std::string& p) {
  const ObjectReader r(j, p, "the tessellation", {"sphere", "plane", "quad", "normals", "plane_far"});
  TessellationOptions t;
  if (const auto* v = r.find("sphere")) t.sphere = static_cast<int>(readInteger(*v, r.path("sphere"), 3, kMaxTessellation));
  if (const auto* v = r.find("plane")) t.plane = static_cast<int>(readInteger(*v, r.path("plane"), 1, kMaxTessellation));
  if (const auto* v = r.find("quad")) t.quad = static_cast<int>(readInteger(*v, r.path("quad"), 1, kMaxTessellation));
  if (const auto* v = r.find("normals")) {
    static const VertexNormalWeighting w[] = {VertexNormalWeighting::Angle, VertexNormalWeighting::Area, VertexNormalWeighting::Face};
    t.normals = w[readChoice(*v, r.path("normals"), {"angle", "area", "face"})];
  }
  if (const auto* v = r.find("plane_far")) t.planeFar = readNonNegative(*v, r.path("plane_far"));
  return t;
}

// render.radiosity: {"elements", "max_edge", "threshold", "max_iterations", "solver", "ambient",
// "levels", "bf_epsilon", "passes", "display", "gather_rays"}.
RadiositySettings radiositySettings(const Json& j, const std::string& p) {
  const ObjectReader r(j, p, "the radiosity settings",
                       {"elements", "max_edge", "threshold", "max_iterations", "solver", "ambient", "levels", "bf_epsilon", "passes",
                        "display", "gather_rays"});
  RadiositySettings s;
  if (const auto* v = r.find("elements")) s.elements = static_cast<int>(readInteger(*v, r.path("elements"), 0, 1000000));
  if (const auto* v = r.find("max_edge")) s.maxEdge = readNonNegative(*v, r.path("max_edge"));
  if (const auto* v = r.find("threshold")) {
    s.threshold = readPositive(*v, r.path("threshold"));
    if (!(s.threshold < 1.0f))
      failAt(r.path("threshold"), fmt::format("expected the residual (unshot power over emitted power) to stop at, 0 < t < 1, found {}", s.threshold));
  }
  if (const auto* v = r.find("max_iterations")) s.maxIterations = static_cast<int>(readInteger(*v, r.path("max_iterations"), 1, 100000000));
  if (const auto* v = r.find("solver")) {
    s.solver = static_cast<RadiositySolver>(
        readChoice(*v, r.path("solver"), std::vector<std::string>(std::begin(kRadiositySolverNames), std::end(kRadiositySolverNames))));
  }
  if (const auto* v = r.find("ambient")) s.ambient = readBool(*v, r.path("ambient"));
  if (const auto* v = r.find("levels")) s.levels = static_cast<int>(readInteger(*v, r.path("levels"), 0, 12));
  if (const auto* v = r.find("bf_epsilon")) {
    s.bfEpsilon = readPositive(*v, r.path("bf_epsilon"));
    if (!(s.bfEpsilon < 1.0f))
      failAt(r.path("bf_epsilon"), fmt::format("expected the link power to refine at, over the emitted power, 0 < ε < 1, found {}", s.bfEpsilon));
  }
  if (const auto* v = r.find("passes")) s.passes = static_cast<int>(readInteger(*v, r.path("passes"), 1, 20));
  if (const auto* v = r.find("display"))
    s.display = static_cast<RadiosityDisplay>(
        readChoice(*v, r.path("display"), std::vector<std::string>(std::begin(kRadiosityDisplayNames), std::end(kRadiosityDisplayNames))));
  if (const auto* v = r.find("gather_rays")) s.gatherRays = static_cast<int>(readInteger(*v, r.path("gather_rays"), 1, 4096));
  return s;
}

}  // namespace

void parseAlgorithmRenderKeys(const ObjectReader& r, RenderSettings& rs) {
  if (const auto* v = r.find("algorithm")) rs.algorithm = static_cast<GlobalAlgorithm>(readChoice(*v, r.path("algorithm"), kAlgorithms));
  if (const auto* v = r.find("threshold")) {
    rs.threshold = readNonNegative(*v, r.path("threshold"));
    if (!(rs.threshold < 1.0f))
      failAt(r.path("threshold"),
             fmt::format("expected the path-weight threshold of adaptive termination, 0 ≤ t < 1 (0: trace every "
                         "branch to max_depth), found {}",
                         rs.threshold));
  }
  if (const auto* v = r.find("filter")) rs.filter = filterSpec(*v, r.path("filter"));
  if (const auto* v = r.find("dispersion"))
    rs.dispersion = readChoice(*v, r.path("dispersion"), {"hero", "split"}) == 0 ? DispersionMode::Hero : DispersionMode::Split;
  if (const auto* v = r.find("tessellation")) rs.raster.tessellation = tessellationOptions(*v, r.path("tessellation"));
  if (const auto* v = r.find("radiosity")) rs.radiosity = radiositySettings(*v, r.path("radiosity"));
  if (const auto* v = r.find("interpolation"))
    rs.raster.interpolation = readChoice(*v, r.path("interpolation"), {"screen", "perspective"}) == 0 ? RasterInterpolation::Screen
                                                                                                      : RasterInterpolation::Perspective;
  parsePathRenderKeys(r, rs);  // render.path (path_settings_keys.cpp)
}

}  // namespace spectral
