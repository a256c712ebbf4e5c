#include "global_analysis.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace spectral {

namespace {

bool flat(const Spectrum& s) {
  if (s.isConstant()) return true;
  const float v0 = s(kLambdaMin);
  float peak = 0.0f;
  for (float l = kLambdaMin; l <= kLambdaMax; l += 1.0f) peak = std::max(peak, std::fabs(s(l)));
  for (float l = kLambdaMin; l <= kLambdaMax; l += 1.0f)
    if (!(std::fabs(s(l) - v0) <= 1e-6f * peak)) return false;
  return true;
}

const char* transparencyName(TransparencyMode m) {
  switch (m) {
    case TransparencyMode::None: return "none";
    case TransparencyMode::Interpolated: return "interpolated";
    case TransparencyMode::ScreenDoor: return "screen_door";
    case TransparencyMode::Filtered: return "filtered";
  }
  return "?";
}

const char* filterName(PixelFilterType t) {
  switch (t) {
    case PixelFilterType::Box: return "box";
    case PixelFilterType::Gaussian: return "gaussian";
    case PixelFilterType::Mitchell: return "mitchell";
  }
  return "?";
}

}  // namespace

std::string opticsVaryWithWavelength(const Material& m) {
  const MaterialOptics& o = m.optics;
  if (!flat(o.kt)) return fmt::format("material '{}' has a k_t that varies with λ ({})", m.name, o.kt.describe());
  if (!flat(o.absorption))
    return fmt::format("material '{}' has an absorption a(λ) that varies with λ ({})", m.name, o.absorption.describe());
  if (!flat(o.filterR) || !flat(o.filterT)) return fmt::format("material '{}' has a filter F(λ) that varies with λ", m.name);
  return {};
}

void describeGlobalModels(const Scene& scene, std::vector<std::string>& uses, std::vector<std::string>& skips) {
  const RenderSettings& r = scene.render;
  const bool global = isGlobalAlgorithm(r.algorithm);
  std::vector<std::string> transmitting, dispersive, absorbing, filtered, transparent, hallKt;
  for (const Material& m : scene.materials) {
    const MaterialOptics& o = m.optics;
    if (!o.transmits()) continue;
    transmitting.push_back(m.name);
    if (m.hasIor && m.ior.isDispersive()) dispersive.push_back(fmt::format("{} ({})", m.name, m.ior.describe()));
    if (o.hasAbsorption()) absorbing.push_back(m.name);
    if (o.hasFilters()) filtered.push_back(m.name);
    if (o.transparency != TransparencyMode::None)
      transparent.push_back(fmt::format("{} ({})", m.name, transparencyName(o.transparency)));
    if (o.hallTransmission == HallTransmissionCoefficient::Kt) hallKt.push_back(m.name);
  }
  if (r.algorithm == GlobalAlgorithm::Path) {  // the path tracer (path_integrator.h): physical units
    uses.push_back(fmt::format("algorithm: path (spectral Monte-Carlo path tracer, max depth {}, Russian roulette from "
                               "bounce {}{})",
                               r.maxDepth, r.path.rouletteDepth,
                               r.path.preset == PathPreset::Reference ? ", the reference preset" : ""));
    uses.push_back("physical units: k_d is the diffuse reflectance ρ(λ) ≤ 1, a surface reflects ρ·E/π; only the diffuse "
                   "part is used (k_s, k_t and the local model ignored: Lambertian transport); emission is radiance, an "
                   "area light M/π (its stand-in shape counted once with it); ambient lights ignored (not a physical source)");
    skips.push_back("ambient light: all (not a physical source)");
    return;
  }
  uses.push_back(fmt::format("algorithm: {}{}", globalAlgorithmName(r.algorithm),
                             global ? fmt::format(" (max depth {}, adaptive termination below path weight {})", r.maxDepth,
                                                  r.threshold)
                                    : ""));
  const PixelFilterSpec& f = r.filter;
  uses.push_back(fmt::format("pixel filter: {} of radius {} px{}", filterName(f.type), f.radius,
                             f.type == PixelFilterType::Gaussian   ? fmt::format(", σ = {}", f.sigma)
                             : f.type == PixelFilterType::Mitchell ? fmt::format(", B = {}, C = {}", f.b, f.c)
                                                                   : ""));
  if (!transmitting.empty()) {
    uses.push_back(fmt::format("transmission (k_t ≠ 0): {}", fmt::join(transmitting, ", ")));
    if (!absorbing.empty()) uses.push_back(fmt::format("Beer–Lambert absorption inside: {}", fmt::join(absorbing, ", ")));
    if (!filtered.empty()) uses.push_back(fmt::format("Hall filter transmittances F_r, F_t: {}", fmt::join(filtered, ", ")));
    if (!transparent.empty())
      uses.push_back(fmt::format("transparency without refraction: {}", fmt::join(transparent, ", ")));
    if (r.algorithm == GlobalAlgorithm::Hall)
      uses.push_back(fmt::format("Hall's transmitted terms weighted by {}", hallKt.empty() ? "k_s (the lecture's form)"
                                                                               : hallKt.size() == transmitting.size()
                                                                                   ? "k_t (Hall's paper)"
                                                                                   : fmt::format("k_t for {}, k_s for the others",
                                                                                                 fmt::join(hallKt, ", "))));
    if (!dispersive.empty())
      uses.push_back(fmt::format("dispersion (n varies with λ): {}", fmt::join(dispersive, ", ")));
  }

  if (!global) {
    skips.push_back(transmitting.empty()
                        ? "secondary rays: none (local algorithm)"
                        : "secondary rays: none but the transparency blends (local algorithm: transmission shows as the "
                          "highlight k_t·cos^p(φ) only)");
    return;
  }
  if (transmitting.empty())
    skips.push_back("refraction rays: none (no material transmits)");
  else
    skips.push_back(fmt::format("refraction rays: only from the {} transmitting material{}", transmitting.size(),
                                transmitting.size() == 1 ? "" : "s"));
  if (dispersive.empty())
    skips.push_back("dispersion: none, all wavelengths stay on one path through every interface");
  else
    skips.push_back(fmt::format("dispersion: refractions at the dispersive interfaces {}; every other interface keeps all "
                                "wavelengths on one path; a path that carries one wavelength is shaded at it alone",
                                r.dispersion == DispersionMode::Split
                                    ? "split into one path per wavelength (render.dispersion \"split\")"
                                    : "keep the hero wavelength and end the others (render.dispersion \"hero\")"));
  if (absorbing.empty()) skips.push_back("media: no absorption anywhere, no Beer–Lambert factor");
}

}  // namespace spectral
