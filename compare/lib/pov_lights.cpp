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

namespace {

// POV-Ray's spotlight edge (Attenuate_Light): 1 inside `radius`, 0 outside `falloff`, between
// them cubic_spline(cos falloff, cos radius, cos γ) = s²(3 − 2s).
double povSpotStep(double radiusDeg, double falloffDeg, double gammaDeg) {
  const double c = std::cos(gammaDeg * M_PI / 180.0), cr = std::cos(radiusDeg * M_PI / 180.0),
               cf = std::cos(falloffDeg * M_PI / 180.0);
  if (c >= cr) return 1.0;
  if (c < cf || cr <= cf) return 0.0;
  const double s = (c - cf) / (cr - cf);
  return s * s * (3.0 - 2.0 * s);
}

}  // namespace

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
  f.innerDeg = last < p.size() && last > 0 ? std::min(p[last - 1].first, f.coneDeg) : f.coneDeg;
  // Least squares through the origin of ln(I/i0) = t·ln(cos γ), over 0 < γ < cone with I > 0.
  double sxy = 0.0, sxx = 0.0;
  for (const auto& [g, value] : p) {
    const double c = std::cos(g * M_PI / 180.0);
    if (g <= 0.0 || g > f.innerDeg || g >= f.coneDeg || value <= 0.0 || f.i0 <= 0.0 || c <= 0.0) continue;
    const double x = std::log(c), y = std::log(value / f.i0);
    sxy += x * y;
    sxx += x * x;
  }
  f.tightness = sxx > 0.0 ? std::max(0.0, sxy / sxx) : 0.0;
  for (const auto& [g, value] : p) {
    const double model = f.i0 * std::pow(std::max(0.0, std::cos(g * M_PI / 180.0)), f.tightness) *
                         povSpotStep(f.innerDeg, f.coneDeg, g);
    if (f.i0 > 0.0) f.maxRelError = std::max(f.maxRelError, std::fabs(model - value) / f.i0);
  }
  return f;
}

namespace {

std::string spotlightLines(const Vec3& at, double radiusDeg, double falloffDeg, double tightness) {
  return fmt::format("  spotlight\n  point_at {}\n  radius {:.7g}\n  falloff {:.7g}\n  tightness {:.7g}\n", vec(at),
                     radiusDeg, falloffDeg, tightness);
}

// The POV-Ray form of each light type: one overload per alternative of spectral::LightParams
// (the visit in povLight fails to compile when a type has none). Each returns the light_source
// block and adds its fidelity rows; `colour` is the light's spectrum as RGB.
struct PovLightMapper {
  const spectral::Light& l;
  const std::string& name;
  Imath::V3d colour;
  const spectral::RgbColorSpace& cs;
  FidelityTable& fid;

  // POV-Ray's ambient_light in global_settings carries it (pov_translate.cpp).
  std::string operator()(const spectral::AmbientLight&) const {
    fid.add(name + " ambient", Fidelity::Exact, "global_settings ambient_light, finish ambient k_a/k_d per channel");
    return "";
  }

  // A parallel light placed far up-stream; POV-Ray's parallel lights have no falloff.
  std::string operator()(const spectral::DirectionalLight& d) const {
    const Vec3 dir = d.direction.normalized();
    fid.add(name + " directional", Fidelity::Exact, "parallel light, point_at along the direction");
    return fmt::format("light_source {{\n  {}\n  color {}\n  parallel\n  point_at {}\n}}\n", vec(-dir * 1.0e5f), rgb(colour),
                       vec(Vec3(0, 0, 0)));
  }

  std::string operator()(const spectral::PointLight& p) const {
    const Fade fade = attenuation(p.attenuation);
    return lightSource(p.position, colour * fade.colourScale, fade, "");
  }

  // POV-Ray: pow(cos δ, tightness) · cubic_spline(cos falloff, cos radius, cos δ); with
  // radius = falloff = α the spline is a step at α: the lecture's cos^c_s(δ) for δ < α.
  std::string operator()(const spectral::SpotLight& s) const {
    const Fade fade = attenuation(s.attenuation);
    fid.add(name + " spot", Fidelity::Exact, "radius = falloff = α, tightness = c_s");
    return lightSource(s.position, colour * fade.colourScale, fade, spotlightLines(s.position + s.direction.normalized(), s.angleDeg, s.angleDeg, s.exponent));
  }

  std::string operator()(const spectral::GoniometricLight& g) const {
    const Fade fade = attenuation(g.attenuation);
    if (!g.table) return lightSource(g.position, colour * fade.colourScale, fade, "");
    const GoniometricSpotFit f = fitGoniometricSpot(*g.table);
    const Vec3 axis = f.reversed ? -g.direction.normalized() : g.direction.normalized();
    fid.add(name + " goniometric", Fidelity::Approximate,
            fmt::format("POV-Ray has no intensity tables: spotlight I(0)·cos^{:.3g}(γ) to {:.3g}° (radius), a smooth step to 0 "
                        "at {:.3g}° (falloff), fitted to the "
                        "table{}{}; largest deviation {:.2g} of I(0)",
                        f.tightness, f.innerDeg, f.coneDeg, f.rotationallySymmetric ? "" : " averaged over C (it is not symmetric)",
                        f.reversed ? ", γ from the reversed axis (the table lights the far hemisphere)" : "",
                        f.maxRelError));
    return lightSource(g.position, colour * fade.colourScale * f.i0, fade, spotlightLines(g.position + axis, f.innerDeg, f.coneDeg, f.tightness));
  }

  std::string operator()(const spectral::AreaLight& a) const;

 private:
  // f(r) as POV-Ray's fade (pov_attenuation.h), with its fidelity row.
  Fade attenuation(const spectral::Attenuation& att) const {
    Fade fade = mapAttenuation(att.c);
    fid.add(name + fmt::format(" attenuation [{}, {}, {}]", att.c[0], att.c[1], att.c[2]), fade.level, fade.note);
    return fade;
  }
  // `c` is the colour with the fade's scale applied.
  std::string lightSource(const Vec3& position, const Imath::V3d& c, const Fade& fade, const std::string& spot) const {
    return fmt::format("light_source {{\n  {}\n  color {}\n{}{}}}\n", vec(position), rgb(c), spot, fade.sdl);
  }
};

// A Lambertian emitter of exitance M as nx × ny POV-Ray lights, one at the centre of each of
// the strata our sampler uses (on a disc: through the same concentric map), each a spotlight
// along the normal with tightness 1 and radius = falloff = 90° (cos θ_Q exactly) and the
// inverse-square fade of pov_attenuation.h, carrying 1/(nx·ny) of the intensity M·A/π. Separate
// lights, not one area_light: POV-Ray's area lights multiply the lightlets' mean visibility by
// their mean unshadowed light, where the integral (and ours) averages the products.
std::string PovLightMapper::operator()(const spectral::AreaLight& a) const {
  const int n = std::max(1, a.samples);
  const int nx = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const int ny = (n + nx - 1) / nx;
  const auto* quadEmitter = std::get_if<spectral::QuadEmitter>(&a.emitter);
  const auto* disc = std::get_if<spectral::DiscEmitter>(&a.emitter);
  const bool quad = quadEmitter != nullptr;
  Vec3 normal(0.0f), t(0.0f), b(0.0f);
  double area;
  if (quad) {
    const Vec3 c = quadEmitter->edge1.cross(quadEmitter->edge2);
    area = c.length();
    normal = c.normalized();
  } else {
    normal = disc->direction.normalized();
    t = std::fabs(normal.x) < 0.9f ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    t = (t - normal * t.dot(normal)).normalized();
    b = normal.cross(t);
    area = M_PI * disc->radius * disc->radius;
  }
  const Fade fade = mapAttenuation({1.0f, 0.0f, 0.0f});
  // Radiance M/π over the area: the intensity along the normal is M·A/π, shared by the lights.
  const Imath::V3d colour = emissionRgb(l.intensity, cs) * (area / M_PI) * fade.colourScale / (nx * ny);
  // Shapes in the light's plane (the ceiling, the emitting panel) must not shadow it: ours stop
  // the shadow segment just short of the light; POV-Ray's grazing shadow rays would hit them,
  // so its lights sit a 10⁻⁴ of the light's size in front of the plane.
  const float size = quad ? std::max(quadEmitter->edge1.length(), quadEmitter->edge2.length()) : 2.0f * disc->radius;
  const Vec3 lift = normal * (1e-4f * size);
  std::string o;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const float u = (static_cast<float>(i) + 0.5f) / nx, v = (static_cast<float>(j) + 0.5f) / ny;
      Vec3 p;
      if (quad) {
        p = quadEmitter->corner + quadEmitter->edge1 * u + quadEmitter->edge2 * v;
      } else {
        // Shirley & Chiu's concentric map of the square onto the disc.
        const float a = 2.0f * u - 1.0f, c = 2.0f * v - 1.0f;
        float r = 0.0f, phi = 0.0f;
        if (a != 0.0f || c != 0.0f) {
          if (std::fabs(a) > std::fabs(c)) {
            r = a;
            phi = static_cast<float>(M_PI / 4.0) * (c / a);
          } else {
            r = c;
            phi = static_cast<float>(M_PI / 2.0) - static_cast<float>(M_PI / 4.0) * (a / c);
          }
        }
        p = disc->position + (t * std::cos(phi) + b * std::sin(phi)) * (r * disc->radius);
      }
      p += lift;
      o += fmt::format("light_source {{\n  {}\n  color {}\n", vec(p), rgb(colour));
      o += spotlightLines(p + normal, 90.0, 90.0, 1.0);
      o += fade.sdl + "}\n";
    }
  fid.add(name + (quad ? " area (quad)" : " area (disc)"), Fidelity::Approximate,
          fmt::format("{}×{} POV-Ray lights at the centres of our strata{}, each cos θ_Q (spotlight, tightness 1) "
                      "and 1/r² with its own shadow ray: the same sum as ours with fixed instead of jittered points "
                      "(a midpoint rule against our stratified estimate; they differ by noise and penumbra banding)",
                      nx, ny, quad ? "" : " (the concentric map)"));
  if (a.twoSided) fid.add(name + " two-sided", Fidelity::None, "the POV-Ray lights emit on the front side only");
  return o;
}

}  // namespace

std::string povLight(const spectral::Light& l, const spectral::RgbColorSpace& cs, FidelityTable& fid) {
  const std::string name = "light '" + l.name + "'";
  if (!l.is<spectral::AmbientLight>()) {
    const bool flat = isFlat(l.intensity);
    fid.add(name + " spectrum", flat ? Fidelity::Exact : Fidelity::Approximate,
            flat ? "flat spectrum: its RGB is exact" : "reduced to RGB; products with surface spectra are not RGB products");
  }
  return l.visit(PovLightMapper{l, name, emissionRgb(l.intensity, cs), cs, fid});
}

}  // namespace spectral::compare
