#include "pov_lights.h"

#include <algorithm>
#include <cmath>

#include "pov_attenuation.h"
#include "pov_sdl.h"
#include "spectrum_rgb.h"

namespace spectral::compare {

using spectral::Vec3;
using sdl::rgb;
using sdl::vec;

GoniometricSpotFit fitGoniometricSpot(const spectral::GoniometricTable& t) {
  GoniometricSpotFit f;
  const size_t nv = t.vertical.size(), nh = t.horizontal.size();
  std::vector<double> profile(nv, 0.0);
  for (size_t v = 0; v < nv; ++v) {
    double sum = 0.0;
    for (size_t h = 0; h < nh; ++h) sum += t.at(h, v);
    profile[v] = sum / static_cast<double>(nh);
    for (size_t h = 0; h < nh; ++h)
      if (std::fabs(t.at(h, v) - profile[v]) > 1e-6 * std::max(1.0f, t.maxValue)) f.rotationallySymmetric = false;
  }
  // The averaged profile as (angle from the spotlight's axis, value), that angle increasing.
  const size_t peak = static_cast<size_t>(std::max_element(profile.begin(), profile.end()) - profile.begin());
  f.reversed = t.vertical[peak] > 90.0f;
  std::vector<std::pair<double, double>> p;
  for (size_t v = 0; v < nv; ++v) p.push_back({f.reversed ? 180.0 - t.vertical[v] : t.vertical[v], profile[v]});
  std::sort(p.begin(), p.end());
  f.i0 = p.front().first == 0.0 ? p.front().second : 0.0;
  // The cone: the first angle from which on every value is zero.
  size_t last = p.size();
  while (last > 0 && p[last - 1].second <= 0.0) --last;
  f.coneDeg = std::min(last < p.size() ? p[last].first : 180.0, 90.0);
  // Least squares through the origin of ln(I/i0) = t·ln(cos γ), over 0 < γ < cone with I > 0.
  double sxy = 0.0, sxx = 0.0;
  for (const auto& [g, value] : p) {
    const double c = std::cos(g * M_PI / 180.0);
    if (g <= 0.0 || g >= f.coneDeg || value <= 0.0 || f.i0 <= 0.0 || c <= 0.0) continue;
    const double x = std::log(c), y = std::log(value / f.i0);
    sxy += x * y;
    sxx += x * x;
  }
  f.tightness = sxx > 0.0 ? std::max(0.0, sxy / sxx) : 0.0;
  for (const auto& [g, value] : p) {
    const double model = g < f.coneDeg ? f.i0 * std::pow(std::cos(g * M_PI / 180.0), f.tightness) : 0.0;
    if (f.i0 > 0.0) f.maxRelError = std::max(f.maxRelError, std::fabs(model - value) / f.i0);
  }
  return f;
}

namespace {

std::string spotlightLines(const Vec3& at, double radiusDeg, double falloffDeg, double tightness) {
  return fmt::format("  spotlight\n  point_at {}\n  radius {:.7g}\n  falloff {:.7g}\n  tightness {:.7g}\n", vec(at),
                     radiusDeg, falloffDeg, tightness);
}

// A Lambertian emitter of exitance M as POV-Ray area light: nx × ny lightlets at the centres
// of the strata our sampler uses (POV-Ray puts them on the corners of an (n−1)-cell grid, so
// the axes shrink by (n−1)/n; `jitter` then moves each within its stratum, as ours), each a spotlight along the normal with tightness 1 and
// radius = falloff = 90°: cos θ_Q exactly; area_illumination applies it per lightlet, and the
// 1/r² of the integral is the fade of pov_attenuation.h.
std::string areaLight(const spectral::Light& l, const spectral::RgbColorSpace& cs, const std::string& name,
                      FidelityTable& fid) {
  const int n = std::max(1, l.samples);
  const int nx = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const int ny = (n + nx - 1) / nx;
  Vec3 centre, a1, a2, normal;
  double area;
  if (l.areaShape == spectral::AreaLightShape::Quad) {
    centre = l.corner + (l.edge1 + l.edge2) * 0.5f;
    a1 = l.edge1;
    a2 = l.edge2;
    const Vec3 c = l.edge1.cross(l.edge2);
    area = c.length();
    normal = c.normalized();
  } else {
    centre = l.position;
    normal = l.direction.normalized();
    Vec3 t = std::fabs(normal.x) < 0.9f ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    t = (t - normal * t.dot(normal)).normalized();
    a1 = t * (2.0f * l.radius);
    a2 = normal.cross(t) * (2.0f * l.radius);
    area = M_PI * l.radius * l.radius;
  }
  const Fade fade = mapAttenuation({1.0f, 0.0f, 0.0f});
  // Radiance M/π over the area: the intensity along the normal is M·A/π.
  const Imath::V3d colour = emissionRgb(l.intensity, cs) * (area / M_PI) * fade.colourScale;
  // Shapes in the light's plane (the ceiling, the emitting panel) must not shadow it: ours stop
  // the shadow segment just short of the light; POV-Ray's grazing shadow rays would hit them,
  // so its lightlets sit a 10⁻⁴ of the light's size in front of the plane.
  centre += normal * (1e-4f * std::max(a1.length(), a2.length()));
  const float s1 = nx > 1 ? static_cast<float>(nx - 1) / nx : 0.0f, s2 = ny > 1 ? static_cast<float>(ny - 1) / ny : 0.0f;
  std::string o = fmt::format("light_source {{\n  {}\n  color {}\n", vec(centre), rgb(colour));
  o += spotlightLines(centre + normal, 90.0, 90.0, 1.0);
  o += fmt::format("  area_light {}, {}, {}, {}\n", vec(a1 * s1), vec(a2 * s2), nx, ny);
  if (l.areaShape == spectral::AreaLightShape::Disc) o += "  circular\n";
  o += "  jitter\n  area_illumination on\n" + fade.sdl + "}\n";
  if (l.areaShape == spectral::AreaLightShape::Quad)
    fid.add(name + " area (quad)", Fidelity::Approximate,
            fmt::format("{}×{} lightlets at our strata centres, each cos θ_Q (spotlight, tightness 1) and 1/r²: the "
                        "same integral, both jittered within the same strata; but POV-Ray multiplies the lightlets' mean visibility by their "
                        "mean unshadowed light, we average the products: they differ in penumbrae and where some "
                        "lightlets are below a surface's horizon",
                        nx, ny));
  else
    fid.add(name + " area (disc)", Fidelity::Approximate,
            fmt::format("circular {}×{} lightlets (POV-Ray's shell map, not our concentric map), each cos θ_Q and 1/r²",
                        nx, ny));
  if (l.twoSided) fid.add(name + " two-sided", Fidelity::None, "POV-Ray's lightlets emit on the front side only");
  return o;
}

}  // namespace

std::string povLight(const spectral::Light& l, const spectral::RgbColorSpace& cs, FidelityTable& fid) {
  const std::string name = "light '" + l.name + "'";
  if (l.type == spectral::LightType::Ambient) {
    fid.add(name + " ambient", Fidelity::Exact, "global_settings ambient_light, finish ambient k_a/k_d per channel");
    return "";
  }
  const bool flat = isFlat(l.intensity);
  fid.add(name + " spectrum", flat ? Fidelity::Exact : Fidelity::Approximate,
          flat ? "flat spectrum: its RGB is exact" : "reduced to RGB; products with surface spectra are not RGB products");
  if (l.type == spectral::LightType::Area) return areaLight(l, cs, name, fid);

  Imath::V3d colour = emissionRgb(l.intensity, cs);
  if (l.type == spectral::LightType::Directional) {
    // A parallel light placed far up-stream; POV-Ray's parallel lights have no falloff.
    const Vec3 d = l.direction.normalized();
    fid.add(name + " directional", Fidelity::Exact, "parallel light, point_at along the direction");
    return fmt::format("light_source {{\n  {}\n  color {}\n  parallel\n  point_at {}\n}}\n", vec(-d * 1.0e5f), rgb(colour),
                       vec(Vec3(0, 0, 0)));
  }
  const Fade fade = mapAttenuation(l.attenuation);
  fid.add(name + fmt::format(" attenuation [{}, {}, {}]", l.attenuation[0], l.attenuation[1], l.attenuation[2]), fade.level,
          fade.note);
  colour *= fade.colourScale;
  std::string spot;
  if (l.type == spectral::LightType::Spot) {
    // POV-Ray: pow(cos δ, tightness) · cubic_spline(cos falloff, cos radius, cos δ); with
    // radius = falloff = α the spline is a step at α: the lecture's cos^c_s(δ) for δ < α.
    spot = spotlightLines(l.position + l.direction.normalized(), l.spotAngleDeg, l.spotAngleDeg, l.spotExponent);
    fid.add(name + " spot", Fidelity::Exact, "radius = falloff = α, tightness = c_s");
  } else if (l.type == spectral::LightType::Goniometric && l.goniometric) {
    const GoniometricSpotFit f = fitGoniometricSpot(*l.goniometric);
    colour *= f.i0;
    const Vec3 axis = f.reversed ? -l.direction.normalized() : l.direction.normalized();
    spot = spotlightLines(l.position + axis, f.coneDeg, f.coneDeg, f.tightness);
    fid.add(name + " goniometric", Fidelity::Approximate,
            fmt::format("POV-Ray has no intensity tables: spotlight I(0)·cos^{:.3g}(γ) for γ < {:.3g}°, fitted to the "
                        "table{}{}; largest deviation {:.2g} of I(0)",
                        f.tightness, f.coneDeg, f.rotationallySymmetric ? "" : " averaged over C (it is not symmetric)",
                        f.reversed ? ", γ from the reversed axis (the table lights the far hemisphere)" : "",
                        f.maxRelError));
  }
  return fmt::format("light_source {{\n  {}\n  color {}\n{}{}}}\n", vec(l.position), rgb(colour), spot, fade.sdl);
}

}  // namespace spectral::compare
