// A material's transmission and interior medium: what the global models (Whitted, Hall) and the
// transparency models read (spectral/models/README.md, "Transparency", "Global models"). Parsed by
// the "transmission" key group (material_transmission_keys.cpp, FORMAT.md "Transmission and media").
// The interface's index n(λ) is Material::ior (parsed with the local keys: the Fresnel term of
// `blinn` and the refraction of the global models use the same index).
#pragma once
#include "../core/spectrum.h"

namespace spectral {

// Transparency without refraction (spectral/models/README.md, same section): I_1 the near surface, I_2 what
// lies behind it along the same ray.
enum class TransparencyMode {
  None,          // no such compositing: a transmitting material refracts (global models)
  Interpolated,  // I = (1 − k_t)·I_1 + k_t·I_2, k_t a scalar: MaterialOptics::ktMean
  ScreenDoor,    // each pixel shows I_1 or I_2 by an ordered 8×8 mask of density ktMean
  Filtered,      // I(λ) = I_1(λ) + k_t(λ)·I_2(λ), per wavelength
};

// Which coefficient multiplies Hall's transmitted terms L_trans,j and L_trans: the lecture (and
// spectral/models/README.md, "Hall") write k_s, Hall's paper (Hall & Greenberg 1983) writes k_t.
enum class HallTransmissionCoefficient { Ks, Kt };

struct MaterialOptics {
  // Specular transmission coefficient k_t(λ) in 0..1. Zero: the material is opaque (no
  // transmitted ray, no transmitted highlight, no medium behind the surface).
  Spectrum kt = Spectrum::constant(0.0f);
  // The scalar k_t of interpolated and screen-door transparency: the mean of k_t(λ) over
  // 360–830 nm (at 1 nm), set by the loader (and by setKt).
  float ktMean = 0.0f;
  // Exponent p > 0 of the specular transmission highlight k_t·cos^p(φ)·I_Lq, cos φ = T·V.
  float p = 1.0f;
  // Absorption coefficient a(λ) ≥ 0 of the interior, per scene unit of length (Beer–Lambert,
  // e^(−a(λ)·l) along every segment of length l inside the object).
  Spectrum absorption = Spectrum::constant(0.0f);
  // Hall's filter transmittances per unit length of the interior, F_r(λ) for reflected and
  // F_t(λ) for transmitted rays travelling inside the object (the factors F^d, d the distance).
  // 1: no filter.
  Spectrum filterR = Spectrum::constant(1.0f), filterT = Spectrum::constant(1.0f);
  TransparencyMode transparency = TransparencyMode::None;
  HallTransmissionCoefficient hallTransmission = HallTransmissionCoefficient::Ks;

  void setKt(const Spectrum& s) {
    kt = s;
    double sum = 0.0;
    int n = 0;
    for (float l = kLambdaMin; l <= kLambdaMax; l += 1.0f, ++n) sum += s(l);
    ktMean = static_cast<float>(sum / n);
  }
  bool transmits() const { return !kt.isZero(); }
  bool hasAbsorption() const { return !absorption.isZero(); }
  bool hasFilters() const {
    return !(filterR.isConstant() && filterR.constantValue() == 1.0f && filterT.isConstant() && filterT.constantValue() == 1.0f);
  }
};

}  // namespace spectral
