#include "local_transparency_integrator.h"

#include "../models/refraction.h"
#include "../models/transmission_highlight.h"

namespace spectral {

namespace {

// L_tspek,j for the light loop; the loop's context has the normal turned to the far side.
template <int N>
struct TransmissionHighlightTerm {
  const SampledSpectrum<N>& kt;
  float p;
  const SampledSpectrum<N>& eta;  // n_view/n_far per wavelength
  SampledSpectrum<N> direct(const ShadingContext& lc, const LightSpectra<N>& l) const {
    const Imath::V3f Nv = -lc.N;
    SampledSpectrum<N> cosPhi(0.0f);
    Imath::V3f T(0.0f);
    for (int i = 0; i < N; ++i)
      cosPhi[i] = i > 0 && eta[i] == eta[i - 1] ? cosPhi[i - 1] : refract(lc.A, Nv, eta[i], T) ? T.dot(lc.L) : 0.0f;
    return transmissionHighlight(kt, cosPhi, p, l.I);
  }
  SampledSpectrum<N> unshadowed(const LightSpectra<N>&) const { return SampledSpectrum<N>(0.0f); }
  bool hasUnshadowed() const { return false; }
  bool wantsOpenGLColors() const { return false; }
};

}  // namespace

template <int N>
SampledSpectrum<N> LocalTransparencyIntegrator<N>::shadeHit(const Ray& ray, const Hit& hit,
                                                            const typename RecursiveTracer<N>::Branch& b,
                                                            Sampler& sampler, RayCounters& counters) const {
  SampledSpectrum<N> L = local_.shade(ray, hit, b.wl, sampler, counters);
  const Material& mat = this->scene_.materials[this->scene_.shapes[hit.shape].material];
  const MaterialOptics& o = mat.optics;
  if (!o.transmits()) return L;
  const auto s = this->interfaceAt(ray, hit, b);
  const SampledSpectrum<N> kt = o.kt.sample(b.wl);
  const SampledSpectrum<N> eta = s.nView / s.nFar;
  L += this->directLight(s, true, b.wl, sampler, counters, TransmissionHighlightTerm<N>{kt, o.p, eta});
  if (o.transparency != TransparencyMode::None) return this->transparency(s, ray, b, L, sampler, counters);
  return L;
}

SPECTRAL_INSTANTIATE_SHADING(LocalTransparencyIntegrator)

}  // namespace spectral
