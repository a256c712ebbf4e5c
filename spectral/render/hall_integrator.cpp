#include "hall_integrator.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "../models/ambient.h"
#include "../models/fresnel.h"
#include "../models/hall.h"
#include "../models/transmission_highlight.h"

namespace spectral {

namespace {

// R_f at cos θ for light in the viewer's medium meeting the surface (dielectric: n_view → n_far;
// conductor: the material's n + ik).
template <int N>
SampledSpectrum<N> reflectance(float cosTheta, const SampledSpectrum<N>& nView, const SampledSpectrum<N>& nFar,
                               const Material& m, const SampledWavelengths<N>& wl) {
  if (m.hasIor && m.ior.isConductor()) return fresnelReflectance(cosTheta, nView, m.ior, wl);
  return fresnelDielectric(cosTheta, nView, nFar);
}

// Hall's {L_diffus,j + L_rspek,j} for the light loop, R_f at cos θ = N·L_j.
template <int N>
struct HallTerm {
  const SurfaceCoefficients<N>& c;
  const SampledSpectrum<N>& nView;
  const SampledSpectrum<N>& nFar;
  const Material& m;
  const SampledWavelengths<N>& wl;
  SampledSpectrum<N> direct(const ShadingContext& lc, const LightSpectra<N>& l) const {
    const SampledSpectrum<N> Rf = c.ks.isZero() ? SampledSpectrum<N>(0.0f) : reflectance(lc.NdotL(), nView, nFar, m, wl);
    return hallLightTerm(c.kd, c.ks, c.m, lc, Rf, l.I);
  }
  SampledSpectrum<N> unshadowed(const LightSpectra<N>&) const { return SampledSpectrum<N>(0.0f); }
  bool hasUnshadowed() const { return false; }
  bool wantsOpenGLColors() const { return false; }
};

// Hall's L_trans,j for a light beyond the surface: the loop's context has the normal turned to
// the far side (lc.N = −N), so N = −lc.N; the light is in the far medium (n_far), the viewer in
// n_view; T_f(θ) = 1 − R_f for light crossing from n_far into n_view at cos θ = |N·L_j|.
template <int N>
struct HallTransmittedTerm {
  const SampledSpectrum<N>& coef;
  float m;
  const SampledSpectrum<N>& nView;
  const SampledSpectrum<N>& nFar;
  SampledSpectrum<N> direct(const ShadingContext& lc, const LightSpectra<N>& l) const {
    const Imath::V3f Nv = -lc.N;
    const SampledSpectrum<N> cosHN = hallHalfVectorCos(lc.L, lc.A, Nv, nFar, nView);
    const SampledSpectrum<N> Tf = fresnelTransmittance(fresnelDielectric(std::fabs(Nv.dot(lc.L)), nFar, nView));
    return hallTransmittedHighlight(coef, cosHN, m, Tf, l.I);
  }
  SampledSpectrum<N> unshadowed(const LightSpectra<N>&) const { return SampledSpectrum<N>(0.0f); }
  bool hasUnshadowed() const { return false; }
  bool wantsOpenGLColors() const { return false; }
};

}  // namespace

template <int N>
HallIntegrator<N>::HallIntegrator(const Scene& scene, const EmbreeScene& geometry, const SkipOptions& skip)
    : RecursiveTracer<N>(scene, geometry, skip) {
  for (const Material& m : scene.materials)
    if (!m.hasIor && (!m.ks.isZero() || m.optics.transmits()))
      throw std::invalid_argument(fmt::format(
          "{}: material '{}' has {} but no index of refraction: Hall's model weights reflection and transmission "
          "with the Fresnel terms R_f(θ, λ) and T_f = 1 − R_f from n(λ); add \"ior\" (e.g. 1.5, \"N-BK7\", \"gold\")",
          scene.path.empty() ? "scene" : scene.path, m.name, m.optics.transmits() ? "k_t" : "k_s"));
  if constexpr (N > 1)
    if (skip.oneLane) this->setOneLane(std::make_unique<HallIntegrator<1>>(scene, geometry, skip));
}

template <int N>
SampledSpectrum<N> HallIntegrator<N>::shadeHit(const Ray& ray, const Hit& hit, const typename RecursiveTracer<N>::Branch& b,
                                               Sampler& sampler, RayCounters& counters) const {
  const auto sh = this->beginShading(ray, hit, b, counters);
  const auto& s = sh.s;
  const SurfaceCoefficients<N>& c = sh.c;
  const Material& mat = *s.mat;
  const MaterialOptics& o = mat.optics;
  const bool transmits = o.transmits();
  const SampledSpectrum<N> kt = transmits ? o.kt.sample(b.wl) : SampledSpectrum<N>(0.0f);
  const SampledSpectrum<N> coef = o.hallTransmission == HallTransmissionCoefficient::Kt ? kt : c.ks;

  SampledSpectrum<N> L = sh.L;
  L += this->directLight(s, false, b.wl, sampler, counters, HallTerm<N>{c, s.nView, s.nFar, mat, b.wl});
  if (transmits && !coef.isZero())
    L += this->directLight(s, true, b.wl, sampler, counters, HallTransmittedTerm<N>{coef, c.m, s.nView, s.nFar});

  // R_f(η) and T_f(ψ) = 1 − R_f(η) of the viewing ray.
  const bool mirror = !c.ks.isZero();
  const SampledSpectrum<N> Rf =
      mirror || transmits ? reflectance(s.cosEta(), s.nView, s.nFar, mat, b.wl) : SampledSpectrum<N>(0.0f);
  auto same = b;  // the reflected branch: same media and wavelengths
  same.depth = b.depth + 1;
  typename HallIntegrator::Arrival ar;
  if (mirror && this->spawn(this->reflectedRay(s), same, c.ks * Rf, false, false, sampler, counters, ar))
    L += hallReflected(c.ks, Rf, this->filterROf(ar.medium, b.wl), ar.distance, ar.L);

  if (transmits && o.transparency != TransparencyMode::None) return this->transparency(s, ray, b, L, sampler, counters);

  const bool tryRefraction = transmits || !this->skip_.transmission;
  if (!tryRefraction) return L;
  std::array<typename HallIntegrator::Refraction, N> rf;
  const int nrf = this->refractions(s, b, rf);
  if (transmits && nrf > 0 && rf[0].split) ++counters.heroSplits;
  const SampledSpectrum<N> Tf = fresnelTransmittance(Rf);
  for (int k = 0; k < nrf; ++k) {
    if (rf[k].tir) continue;  // R_f = 1 there: everything went into L_reflekt
    const SampledSpectrum<N> w = transmits ? coef * rf[k].splitWeight : SampledSpectrum<N>(0.0f);
    if (this->spawn(rf[k].ray, rf[k].child, w * Tf, !transmits, true, sampler, counters, ar))
      L += hallTransmitted(w, Tf, this->filterTOf(ar.medium, b.wl), ar.distance, ar.L);
  }
  return L;
}

SPECTRAL_INSTANTIATE_SHADING(HallIntegrator)

}  // namespace spectral
