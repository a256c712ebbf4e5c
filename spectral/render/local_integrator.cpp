#include "local_integrator.h"

#include <array>
#include <cmath>
#include <limits>

#include "../core/vector_length.h"
#include "../models/local_model.h"
#include "../models/shading_context.h"
#include "../models/surface_coefficients.h"
#include "direct_lighting.h"
#include "local_term.h"
#include "surface_uv.h"

namespace spectral {

template <int N>
LocalIntegrator<N>::LocalIntegrator(const Scene& scene, const EmbreeScene& geometry, const SkipOptions& skip)
    : SceneIntegrator<N>(scene, geometry, skip) {}

template <int N>
SampledSpectrum<N> LocalIntegrator<N>::Li(const Ray& ray, const SampledWavelengths<N>& w, Sampler& sampler,
                                          RayCounters& counters) const {
  Hit hit;
  return LiFrom(ray, geometry_.intersect(ray, hit) ? &hit : nullptr, w, sampler, counters);
}

template <int N>
SampledSpectrum<N> LocalIntegrator<N>::LiFrom(const Ray& ray, const Hit* hit, const SampledWavelengths<N>& w,
                                              Sampler& sampler, RayCounters& counters) const {
  return fogged(ray, hit, hit ? shade(ray, *hit, w, sampler, counters) : SampledSpectrum<N>(0.0f), w, counters);
}

template <int N>
SampledSpectrum<N> LocalIntegrator<N>::fogged(const Ray& ray, const Hit* hit, const SampledSpectrum<N>& L,
                                              const SampledWavelengths<N>& w, RayCounters& counters) const {
  if (!this->hasFog()) return L;  // the distance (a square root) only for fog
  return this->fog(L, hit ? hit->t * vectorLength(ray.dir) : std::numeric_limits<float>::infinity(), w, counters);
}

template <int N>
SampledSpectrum<N> LocalIntegrator<N>::shade(const Ray& ray, const Hit& hit, const SampledWavelengths<N>& w,
                                             RayCounters& counters) const {
  Sampler sampler(0, 0, 0, 0);
  return shade(ray, hit, w, sampler, counters);
}

template <int N>
void LocalIntegrator<N>::LiFromPacket(const PacketSample<N>* samples, int count, SampledSpectrum<N>* out,
                                      RayCounters& counters) const {
  ShadowPacket<N> packet(geometry_);
  std::array<SampledSpectrum<N>, kRayPacket> lit;  // Σ over each point's clear shadow rays
  for (int k = 0; k < count; ++k) {
    const PacketSample<N>& s = samples[k];
    if (s.first) out[k] = shadeWith(*s.ray, *s.first, *s.w, *s.sampler, counters, PacketVisibility<N>{packet, &lit[k]});
  }
  packet.trace();
  for (int k = 0; k < count; ++k) {
    const PacketSample<N>& s = samples[k];
    out[k] = fogged(*s.ray, s.first, s.first ? out[k] + lit[k] : SampledSpectrum<N>(0.0f), *s.w, counters);
  }
}

template <int N>
SampledSpectrum<N> LocalIntegrator<N>::shade(const Ray& ray, const Hit& hit, const SampledWavelengths<N>& w,
                                             Sampler& sampler, RayCounters& counters) const {
  return shadeWith(ray, hit, w, sampler, counters, EmbreeVisibility{geometry_});
}

template <int N>
template <class Visibility>
SampledSpectrum<N> LocalIntegrator<N>::shadeWith(const Ray& ray, const Hit& hit, const SampledWavelengths<N>& w,
                                                 Sampler& sampler, RayCounters& counters,
                                                 const Visibility& visible) const {
  const Shape& shape = scene_.shapes[hit.shape];
  const Material& mat = scene_.materials[shape.material];
  ++counters.shadingPoints;
  counters.shadedWavelengths += N;
  const SurfaceCoefficients<N> c = [&] {  // built in place: no copy of its seven spectra
    if (!mat.kaTexture && !mat.kdTexture) return SurfaceCoefficients<N>::at(mat, w);
    const Imath::V2f uv = surfaceUV(shape, hit);
    return SurfaceCoefficients<N>::at(mat, w, uv.x, uv.y);
  }();

  // Surfaces are two-sided: both normals turn to the side the ray came from.
  const Imath::V3f A = reversedUnit(ray.dir);
  Imath::V3f Ng = hit.Ng, Ns = hit.Ns;
  if (Ng.dot(A) < 0.0f) {
    Ng = -Ng;
    Ns = -Ns;
  }
  LightingPoint p{hit.P, Ng, ShadingContext::make(Ns, A)};

  SampledSpectrum<N> L = localConstantTerm(c, lights_.ambientLight(scene_, w));
  if (!lights_.direct.empty())
    L += sumDirectLightingWith<N>(scene_, lights_, visible, p, w, sampler, counters, skip_, LocalTerm<N>{mat.model, c});
  return L;
}

SPECTRAL_INSTANTIATE_SHADING(LocalIntegrator)

}  // namespace spectral
