#include "local_transparency_integrator.h"

#include "transmission_highlight_term.h"

namespace spectral {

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
