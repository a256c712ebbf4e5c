// The material keys of transmission (FORMAT.md, "Transmission and media"): kt, p, absorption,
// filter / filter_r / filter_t, transparency, hall_transmission_coefficient. They fill
// Material::optics (material_optics.h); the index of refraction is the local group's "ior".
#include <fmt/format.h>

#include "material_keys.h"
#include "part_parsers.h"

namespace spectral {

namespace {

const std::vector<std::string> kTransparency{"none", "interpolated", "screen_door", "filtered"};
const std::vector<std::string> kHallCoefficient{"ks", "kt"};

// A spectrum whose values must lie in [0, 1] (k_t, filter transmittances per unit length).
Spectrum unitSpectrum(const ObjectReader& r, PartContext& ctx, const char* key, const char* what) {
  const Spectrum s = ctx.spectra.parse(r.require(key), r.path(key), RgbSpectrumKind::Reflectance);
  const float peak = s.maxValue();
  if (!(peak <= 1.0f))
    failAt(r.path(key), fmt::format("expected {} in 0..1 at every wavelength, found a peak of {}", what, peak));
  return s;
}

void parseGlobal(const ObjectReader& r, PartContext& ctx, Material& m) {
  MaterialOptics& o = m.optics;
  if (r.has("kt")) o.setKt(unitSpectrum(r, ctx, "kt", "a transmission coefficient k_t(λ)"));
  if (const auto* v = r.find("p")) o.p = readPositive(*v, r.path("p"));
  if (const auto* v = r.find("absorption"))
    o.absorption = ctx.spectra.parse(*v, r.path("absorption"), RgbSpectrumKind::Unbounded);
  if (r.has("filter")) {
    for (const char* k : {"filter_r", "filter_t"})
      if (r.has(k))
        failAt(r.path(k), fmt::format("\"filter\" sets both F_r and F_t; give either it or '{}', not both", k), true);
    o.filterR = o.filterT = unitSpectrum(r, ctx, "filter", "a filter transmittance per unit length F(λ)");
  }
  if (r.has("filter_r")) o.filterR = unitSpectrum(r, ctx, "filter_r", "a filter transmittance per unit length F_r(λ)");
  if (r.has("filter_t")) o.filterT = unitSpectrum(r, ctx, "filter_t", "a filter transmittance per unit length F_t(λ)");
  if (const auto* v = r.find("transparency"))
    o.transparency = static_cast<TransparencyMode>(readChoice(*v, r.path("transparency"), kTransparency));
  if (const auto* v = r.find("hall_transmission_coefficient"))
    o.hallTransmission = static_cast<HallTransmissionCoefficient>(
        readChoice(*v, r.path("hall_transmission_coefficient"), kHallCoefficient));

  if (o.transparency != TransparencyMode::None && !o.transmits())
    failAt(r.path("transparency"),
           fmt::format("transparency \"{}\" blends in what lies behind the surface with k_t; give the material a "
                       "non-zero \"kt\"",
                       kTransparency[static_cast<size_t>(o.transparency)]));
  if (o.transmits() && m.hasIor && m.ior.isConductor())
    failAt(r.path("kt"), "a conductor (an index n + ik) does not transmit; use a dielectric \"ior\" or drop \"kt\"");
}

}  // namespace

MaterialKeyGroup transmissionMaterialKeys() {
  return {"transmission",
          {"kt", "p", "absorption", "filter", "filter_r", "filter_t", "transparency", "hall_transmission_coefficient"},
          &parseGlobal};
}

}  // namespace spectral
