// Fresnel reflectance R_f(θ, λ) of a smooth interface, and T_f = 1 − R_f
// (spectral/models/README.md, "Fresnel reflectance"). Unpolarised light: R = (R_s + R_p)/2.
//
// cosI is cos θ of the angle of incidence measured in the incident medium (index n1), in [0, 1]
// (its absolute value is used). Scalar versions, and SampledSpectrum<N> versions that evaluate
// per wavelength so that n(λ) gives a spectral R_f.
//
// Dielectric (n1, n2 real), with cos ψ from Snell's law (refraction.h):
//   r_s = (n1 cos θ − n2 cos ψ)/(n1 cos θ + n2 cos ψ),  r_p = (n2 cos θ − n1 cos ψ)/(n2 cos θ + n1 cos ψ),
//   R_s = r_s², R_p = r_p²; total internal reflection gives R = 1.
// Conductor (incident medium n1 real, conductor n + ik), the exact expressions for an absorbing
// medium (Born & Wolf, Principles of Optics, §14.2), with η = n/n1, κ = k/n1, s = sin θ, c = cos θ:
//   a² + b² = sqrt((η² − κ² − s²)² + 4η²κ²),  a² = ((a² + b²) + (η² − κ² − s²))/2,
//   R_s = (a² + b² − 2ac + c²)/(a² + b² + 2ac + c²),
//   R_p = R_s·((a² + b²)c² − 2acs² + s⁴)/((a² + b²)c² + 2acs² + s⁴).
// At normal incidence both give ((η − 1)² + κ²)/((η + 1)² + κ²).
#pragma once
#include <cmath>

#include "../color/ior.h"
#include "../core/sampled_spectrum.h"
#include "../core/wavelengths.h"
#include "refraction.h"

namespace spectral {

struct FresnelSP {
  float s = 0.0f, p = 0.0f;  // R_s, R_p
  float unpolarised() const { return 0.5f * (s + p); }
};

inline FresnelSP fresnelDielectricSP(float cosI, float n1, float n2) {
  cosI = std::fmin(std::fabs(cosI), 1.0f);
  float cosT = 0.0f;
  if (!refractedCos(cosI, n1 / n2, cosT)) return {1.0f, 1.0f};
  const double ci = cosI, ct = cosT;
  const double rs = (n1 * ci - n2 * ct) / (n1 * ci + n2 * ct);
  const double rp = (n2 * ci - n1 * ct) / (n2 * ci + n1 * ct);
  return {static_cast<float>(rs * rs), static_cast<float>(rp * rp)};
}
inline float fresnelDielectric(float cosI, float n1, float n2) {
  return fresnelDielectricSP(cosI, n1, n2).unpolarised();
}

inline FresnelSP fresnelConductorSP(float cosI, float n1, float n, float k) {
  const double c = std::fmin(std::fabs(static_cast<double>(cosI)), 1.0);
  const double c2 = c * c, s2 = 1.0 - c2;
  const double eta = static_cast<double>(n) / n1, kappa = static_cast<double>(k) / n1;
  const double t0 = eta * eta - kappa * kappa - s2;
  const double a2b2 = std::sqrt(t0 * t0 + 4.0 * eta * eta * kappa * kappa);
  const double a = std::sqrt(std::fmax(0.0, 0.5 * (a2b2 + t0)));
  const double rs = (a2b2 - 2.0 * a * c + c2) / (a2b2 + 2.0 * a * c + c2);
  const double q = a2b2 * c2 + s2 * s2, r = 2.0 * a * c * s2;
  const double rp = rs * (q - r) / (q + r);
  return {static_cast<float>(rs), static_cast<float>(rp)};
}
inline float fresnelConductor(float cosI, float n1, float n, float k) {
  return fresnelConductorSP(cosI, n1, n, k).unpolarised();
}

template <int N>
SampledSpectrum<N> fresnelDielectric(float cosI, const SampledSpectrum<N>& n1, const SampledSpectrum<N>& n2) {
  SampledSpectrum<N> r;
  for (int i = 0; i < N; ++i) r[i] = fresnelDielectric(cosI, n1[i], n2[i]);
  return r;
}
template <int N>
SampledSpectrum<N> fresnelDielectric(float cosI, float n1, const SampledSpectrum<N>& n2) {
  SampledSpectrum<N> r;
  for (int i = 0; i < N; ++i) r[i] = fresnelDielectric(cosI, n1, n2[i]);
  return r;
}
template <int N>
SampledSpectrum<N> fresnelConductor(float cosI, const SampledSpectrum<N>& n1, const SampledSpectrum<N>& n,
                                    const SampledSpectrum<N>& k) {
  SampledSpectrum<N> r;
  for (int i = 0; i < N; ++i) r[i] = fresnelConductor(cosI, n1[i], n[i], k[i]);
  return r;
}

// R_f for light in a medium of index n1(λ) meeting a surface described by `surface` (dielectric
// or conductor), at the sampled wavelengths.
template <int N>
SampledSpectrum<N> fresnelReflectance(float cosI, const SampledSpectrum<N>& n1, const Ior& surface,
                                      const SampledWavelengths<N>& w) {
  const SampledSpectrum<N> n2 = surface.sampleN(w);
  if (surface.isConductor()) return fresnelConductor(cosI, n1, n2, surface.sampleK(w));
  return fresnelDielectric(cosI, n1, n2);
}

// T_f = 1 − R_f.
template <int N>
SampledSpectrum<N> fresnelTransmittance(const SampledSpectrum<N>& reflectance) {
  return 1.0f - reflectance;
}

}  // namespace spectral
