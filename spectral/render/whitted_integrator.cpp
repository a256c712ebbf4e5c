#include "whitted_integrator.h"

#include <array>

#include "../models/ambient.h"
#include "../models/whitted.h"

namespace spectral {

namespace {

// Whitted's light term for the light loop (direct_lighting.h).
template <int N>
struct WhittedTerm {
  const SurfaceCoefficients<N>& c;
  SampledSpectrum<N> direct(const ShadingContext& lc, const LightSpectra<N>& l) const {
    return whittedLightTerm(c.kd, c.ks, c.m, lc, l.I);
  }
  SampledSpectrum<N> unshadowed(const LightSpectra<N>&) const { return SampledSpectrum<N>(0.0f); }
  bool hasUnshadowed() const { return false; }
  bool wantsOpenGLColors() const { return false; }
};

}  // namespace

template <int N>
SampledSpectrum<N> WhittedIntegrator<N>::shadeHit(const Ray& ray, const Hit& hit,
                                                  const typename RecursiveTracer<N>::Branch& b, Sampler& sampler,
                                                  RayCounters& counters) const {
  const auto sh = this->beginShading(ray, hit, b, counters);
  const auto& s = sh.s;
  const SurfaceCoefficients<N>& c = sh.c;
  const MaterialOptics& o = s.mat->optics;

  SampledSpectrum<N> L = sh.L;
  L += this->directLight(s, false, b.wl, sampler, counters, WhittedTerm<N>{c});

  const bool transmits = o.transmits();
  const bool mirror = !c.ks.isZero();
  auto same = b;  // the reflected branch: same media and wavelengths
  same.depth = b.depth + 1;
  typename WhittedIntegrator::Arrival ar;

  if (transmits && o.transparency != TransparencyMode::None) {
    if (mirror && this->spawn(this->reflectedRay(s), same, c.ks, false, false, sampler, counters, ar)) L += c.ks * ar.L;
    return this->transparency(s, ray, b, L, sampler, counters);
  }

  // The refracted rays (or, with the transmission skip off, a zero-weight one from every surface).
  const bool tryRefraction = transmits || !this->skip_.transmission;
  std::array<typename WhittedIntegrator::Refraction, N> rf;
  const int nrf = tryRefraction ? this->refractions(s, b, rf) : 0;
  if (transmits && nrf > 0 && rf[0].split) ++counters.heroSplits;
  const SampledSpectrum<N> kt = transmits ? o.kt.sample(b.wl) : SampledSpectrum<N>(0.0f);
  // The wavelengths (with their weights) whose transmitted ray is totally reflected: their k_t
  // share goes along R.
  SampledSpectrum<N> tir(0.0f);
  if (transmits)
    for (int k = 0; k < nrf; ++k)
      if (rf[k].tir) tir += rf[k].splitWeight;

  SampledSpectrum<N> Lr(0.0f), Lt(0.0f);
  const SampledSpectrum<N> reflWeight = c.ks + kt * tir;
  if ((mirror || !tir.isZero()) && this->spawn(this->reflectedRay(s), same, reflWeight, false, false, sampler, counters, ar))
    Lr = ar.L;
  Lt = tir * Lr;
  for (int k = 0; k < nrf; ++k)
    if (!rf[k].tir && this->spawn(rf[k].ray, rf[k].child, kt * rf[k].splitWeight, !transmits, true, sampler, counters, ar))
      Lt += rf[k].splitWeight * ar.L;
  return L + whittedSpecular(c.ks, Lr, kt, Lt);
}

SPECTRAL_INSTANTIATE_SHADING(WhittedIntegrator)

}  // namespace spectral
