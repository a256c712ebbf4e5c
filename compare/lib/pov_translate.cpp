#include "pov_translate.h"

#include <cmath>
#include <fmt/format.h>
#include <sstream>

#include "pov_lights.h"
#include "pov_materials.h"
#include "pov_physical.h"
#include "pov_sdl.h"
#include "spectral/color/rgb_colorspace.h"
#include "spectrum_rgb.h"

namespace spectral::compare {
namespace {

using spectral::Vec3;
using sdl::rgb;
using sdl::vec;

// Our camera: forward f = normalise(look_at − position), image right = normalise(up × f),
// image up = f × right (POV-Ray's left-handed convention, so a scene means the same in both).
// POV-Ray shoots the ray direction + x0·right + y0·up with x0, y0 in [−½, ½] through pixel
// centres; giving it these vectors explicitly reproduces our pinhole camera exactly.
std::string cameraBlock(const spectral::Camera& c, FidelityTable& fid) {
  // In double and printed with 12 digits: POV-Ray warns when the vectors are not perpendicular.
  const Imath::V3d pos(c.position), up(c.up);
  const Imath::V3d f = (Imath::V3d(c.lookAt) - pos).normalized();
  const Imath::V3d r = up.cross(f).normalized();
  const Imath::V3d u = f.cross(r);
  const double h = 2.0 * std::tan(c.fovDeg * M_PI / 360.0);
  const double aspect = static_cast<double>(c.width) / c.height;
  fid.add("camera (pinhole, vertical fov)", Fidelity::Exact,
          "explicit direction/right/up vectors; pixel centres at (x+½)/W−½ as in our camera");
  auto v = [](const Imath::V3d& a) { return fmt::format("<{:.12g}, {:.12g}, {:.12g}>", a.x, a.y, a.z); };
  return fmt::format("camera {{\n  perspective\n  location {}\n  direction {}\n  right {}\n  up {}\n}}\n", v(pos), v(f),
                     v(r * (h * aspect)), v(u * h));
}

// Our fog is linear between the near and far distances (k_max → k_min); POV-Ray's is
// exponential, k = t + (1 − t)·e^(−l/D) with the fog colour's transmit t. t = k_min keeps the
// far end; D puts the weight halfway between k_max and k_min at the middle distance.
std::string fogBlock(const spectral::Fog& f, const spectral::RgbColorSpace& cs, FidelityTable& fid) {
  const double t = f.kMin;
  const double mid = 0.5 * (f.nearDistance + f.farDistance);
  const double kMid = 0.5 * (f.kMin + f.kMax);
  const double e = (kMid - t) / std::max(1e-9, 1.0 - t);  // e^(−mid/D)
  const double d = e > 0.0 && e < 1.0 ? -mid / std::log(e) : 1e9;
  fid.add("fog", Fidelity::Approximate,
          fmt::format("POV-Ray's fog is exponential: k = {:.3g} + {:.3g}·e^(−l/{:.4g}) against our linear k from {:.3g} at "
                      "{:.4g} to {:.3g} at {:.4g} (equal at the middle distance)",
                      t, 1.0 - t, d, f.kMax, f.nearDistance, f.kMin, f.farDistance));
  return fmt::format("fog {{\n  fog_type 1\n  distance {:.7g}\n  color {}\n}}\n", d, sdl::rgbt(emissionRgb(f.color, cs), t));
}

std::string shapeGeometry(const spectral::Shape& s, bool uv) {
  if (s.box) {
    // POV-Ray's box with our transform (the same row-vector matrix layout as Imath's).
    const Imath::M44f& m = s.transform;
    return fmt::format("box {{\n  {}, {}\n  {}\n", vec((*s.box)[0]), vec((*s.box)[1]),
                       sdl::matrix(Vec3(m[0][0], m[0][1], m[0][2]), Vec3(m[1][0], m[1][1], m[1][2]),
                                   Vec3(m[2][0], m[2][1], m[2][2]), Vec3(m[3][0], m[3][1], m[3][2])));
  }
  switch (s.type) {
    case spectral::ShapeType::Sphere: return fmt::format("sphere {{\n  {}, {:.7g}\n", vec(s.center), s.radius);
    case spectral::ShapeType::Plane: {
      const Vec3 n = s.normal.normalized();
      return fmt::format("plane {{\n  {}, {:.7g}\n", vec(n), n.dot(s.point));
    }
    case spectral::ShapeType::Quad: {
      const Vec3 p0 = s.corner, p1 = s.corner + s.edge1, p2 = s.corner + s.edge1 + s.edge2, p3 = s.corner + s.edge2;
      return fmt::format("mesh2 {{\n  vertex_vectors {{ 4, {}, {}, {}, {} }}\n{}  face_indices {{ 2, <0, 1, 2>, <0, 2, 3> }}\n",
                         vec(p0), vec(p1), vec(p2), vec(p3),
                         uv ? "  uv_vectors { 4, <0, 0>, <1, 0>, <1, 1>, <0, 1> }\n" : "");
    }
    case spectral::ShapeType::Mesh: {
      std::string o = fmt::format("mesh2 {{\n  vertex_vectors {{ {}", s.positions.size());
      for (const auto& p : s.positions) o += ",\n    " + vec(p);
      o += "\n  }\n";
      if (!s.normals.empty()) {
        o += fmt::format("  normal_vectors {{ {}", s.normals.size());
        for (const auto& n : s.normals) o += ",\n    " + vec(n);
        o += "\n  }\n";
      }
      if (uv && s.uvs.size() == s.positions.size()) {
        o += fmt::format("  uv_vectors {{ {}", s.uvs.size());
        for (const auto& t : s.uvs) o += fmt::format(",\n    <{:.7g}, {:.7g}>", t.x, t.y);
        o += "\n  }\n";
      }
      o += fmt::format("  face_indices {{ {}", s.triangles.size());
      for (const auto& t : s.triangles) o += fmt::format(",\n    <{}, {}, {}>", t[0], t[1], t[2]);
      o += "\n  }\n";
      return o;
    }
  }
  return "";
}

}  // namespace

PovTranslation translateToPov(const spectral::Scene& source, const PovTranslateOptions& optIn) {
  PovTranslation t;
  // The physical algorithms (path, radiosity) against POV-Ray's radiosity, in physical units
  // (pov_physical.h): the scene with its lights scaled by 1/π and its ambient light removed.
  const bool physical = isPhysicalAlgorithm(source.render.algorithm);
  PovTranslateOptions opt = optIn;
  const spectral::Scene scene = physical ? povPhysicalScene(source) : source;
  std::vector<bool> noRadiosity(scene.shapes.size(), false);
  if (physical) {
    if (!opt.radiosity) opt.radiosity = convergedPovRadiosity(source);
    noRadiosity = povPhysicalNoRadiosity(source, t.fidelity);
  }
  const spectral::RgbColorSpace& cs =
      spectral::colorSpace(opt.colorSpace.empty() ? scene.render.colorSpace : opt.colorSpace);
  t.width = scene.camera.width;
  t.height = scene.camera.height;
  std::ostringstream o;
  o << "// Generated from " << scene.path << " by the spectral toolkit's compare tool. Do not edit:\n"
    << "// the scene file is the single source of truth.\n#version 3.7;\n";

  Imath::V3d ambient(0.0);
  for (const auto& l : scene.lights)
    if (l.is<spectral::AmbientLight>()) ambient += emissionRgb(l.intensity, cs);
  // The ray tree: POV-Ray counts the camera ray as level 1; adc_bailout is our threshold.
  std::string radiosity;
  if (opt.radiosity) {
    const PovRadiosity& r = *opt.radiosity;
    radiosity = fmt::format(
        "  radiosity {{\n    count {}\n    recursion_limit {}\n    error_bound {:.7g}\n    pretrace_start {:.7g}\n"
        "    pretrace_end {:.7g}\n    brightness {:.7g}\n    nearest_count {}\n    low_error_factor {:.7g}\n"
        "    minimum_reuse {:.7g}\n    gray_threshold 0\n    always_sample off\n  }}\n",
        r.count, r.recursionLimit, r.errorBound, r.pretraceStart, r.pretraceEnd, r.brightness, r.nearestCount,
        r.lowErrorFactor, r.minimumReuse);
    t.fidelity.add("radiosity", Fidelity::Approximate,
                   fmt::format("POV-Ray's radiosity ({} samples, {} bounces, error bound {:.3g}): irradiance caching, "
                               "its ambient term replaces ambient_light",
                               r.count, r.recursionLimit, r.errorBound));
  }
  o << fmt::format("global_settings {{\n  assumed_gamma 1.0\n  ambient_light {}\n  max_trace_level {}\n  adc_bailout {:.7g}\n{}}}\n",
                   rgb(ambient), std::max(1, scene.render.maxDepth + 1),
                   !spectral::isGlobalAlgorithm(scene.render.algorithm) ? 1.0 / 255.0 : scene.render.threshold,
                   radiosity);
  o << "background { rgb 0 }\n";
  o << cameraBlock(scene.camera, t.fidelity);
  if (spectral::isGlobalAlgorithm(scene.render.algorithm))  // a raster algorithm is local: no ray tree
    t.fidelity.add(fmt::format("{} ray tree, depth {}", spectral::globalAlgorithmName(scene.render.algorithm),
                               scene.render.maxDepth),
                   Fidelity::Exact, "max_trace_level depth + 1, adc_bailout = our threshold");
  if (scene.fog) o << fogBlock(*scene.fog, cs, t.fidelity);
  for (const auto& l : scene.lights) o << povLight(l, cs, t.fidelity);

  for (const auto& s : scene.shapes) {
    const spectral::Material& m = scene.materials.at(static_cast<size_t>(s.material));
    const PovLook look = povLook(m, s, scene, cs, t.fidelity, t.images, opt.dispersionSamples);
    const std::string geometry = shapeGeometry(s, look.uvMapped);
    o << "// " << s.name << "\n" << geometry << "  " << look.texture << "\n";
    if (!look.interior.empty()) o << "  " << look.interior << "\n";
    if (look.transparent) o << "  no_shadow\n";
    if (noRadiosity[static_cast<size_t>(&s - scene.shapes.data())]) o << "  no_radiosity\n";
    o << "}\n";
    if (look.transparent) o << "// " << s.name << ": opaque shadow twin\n" << geometry << "  " << povShadowTwinModifiers() << "}\n";
  }
  t.sdl = o.str();

  const int spp = opt.spp > 0 ? opt.spp : scene.render.spp;
  t.renderArgs = {fmt::format("+W{}", t.width), fmt::format("+H{}", t.height)};
  if (opt.antialias) {
    const PovAntialias& aa = *opt.antialias;
    t.renderArgs.insert(t.renderArgs.end(), {fmt::format("+A{:.4f}", aa.threshold), fmt::format("+AM{}", aa.method),
                                             fmt::format("+R{}", aa.depth), aa.jitter ? "+J1.0" : "+J0.0"});
    t.fidelity.add("antialiasing", Fidelity::Approximate,
                   fmt::format("POV-Ray method {}, threshold {:g}, depth {}{}: its own adaptive sampling", aa.method,
                               aa.threshold, aa.depth, aa.jitter ? ", jittered" : ""));
  } else if (spp > 1) {
    // Method 1 supersampling with threshold 0 samples every pixel on an R×R grid, jittered:
    // the nearest POV-Ray has to our stratified spp samples with a box filter.
    const int r = std::max(2, static_cast<int>(std::lround(std::sqrt(static_cast<double>(spp)))));
    t.renderArgs.insert(t.renderArgs.end(), {"+A0.0", "+AM1", fmt::format("+R{}", std::min(r, 9)), opt.jitter ? "+J1.0" : "+J0.0"});
    if (opt.jitter)
      t.fidelity.add(fmt::format("antialiasing {} spp", spp), Fidelity::Approximate,
                     fmt::format("POV-Ray method 1, {}×{} jittered, against our stratified samples", r, r));
    else
      t.fidelity.add(fmt::format("antialiasing {} spp", spp), Fidelity::Approximate,
                     fmt::format("both on the same {0}×{0} grid of sub-pixel centres (POV-Ray method 1, +J0; ours "
                                 "pixel sampling \"grid\"); POV-Ray adds its pixel-centre sample: (centre + {1})/{2}",
                                 r, r * r, r * r + 1));
  } else {
    t.renderArgs.push_back("-A");
    t.fidelity.add("antialiasing off", Fidelity::Exact, "one ray through each pixel centre");
  }
  if (scene.render.filter.type != spectral::PixelFilterType::Box || scene.render.filter.radius != 0.5f)
    t.fidelity.add("pixel filter", Fidelity::Approximate, "POV-Ray averages its samples in the pixel (a box filter)");
  return t;
}

void writePovImages(const PovTranslation& t, const std::filesystem::path& dir) {
  for (const PovImage& i : t.images) writeRgbImage((dir / i.name).string(), i.image);
}

}  // namespace spectral::compare
