// What every integrator of the ray-traced path provides: the radiance arriving along a ray at
// the sampled wavelengths. The renderer owns pixels, samples and the film; integrators own
// the illumination (local, Whitted, Hall: scene_integrator.h).
#pragma once
#include <cstdint>
#include <memory>
#include <type_traits>

#include "../core/wavelength_counts.h"

#include "../core/sampled_spectrum.h"
#include "../core/wavelengths.h"
#include "ray.h"
#include "sampler.h"

namespace spectral {

// Work done, counted per thread and summed: tests use it to show that work is skipped.
struct RayCounters {
  std::uint64_t camera = 0;     // rays from the camera
  std::uint64_t shadow = 0;     // shadow rays traced
  std::uint64_t secondary = 0;  // reflected / refracted rays
  // Work the local models skip or do (scene_analysis.h says when):
  std::uint64_t shadowSkipped = 0;      // light samples that got no shadow ray: they cannot reach
                                        // the point (spot cone, behind, cut-off)
  std::uint64_t fogBlends = 0;          // fog blends evaluated
  std::uint64_t shadingPoints = 0;      // surface points shaded
  std::uint64_t shadedWavelengths = 0;  // Σ over shaded points of the wavelengths evaluated there
  // The global models (recursive_tracer.h says when each happens):
  std::uint64_t refracted = 0;     // transmitted rays (part of `secondary`)
  std::uint64_t heroSplits = 0;    // refractions at a dispersive interface that ended the secondary
                                   // wavelengths of their branch (SampledWavelengths::terminateSecondary)
  std::uint64_t cutByWeight = 0;   // branches not traced: path weight at or below render.threshold
  std::uint64_t cutByDepth = 0;    // branches not traced: render.max_depth reached
  RayCounters& operator+=(const RayCounters& o) {
    camera += o.camera;
    shadow += o.shadow;
    secondary += o.secondary;
    shadowSkipped += o.shadowSkipped;
    fogBlends += o.fogBlends;
    shadingPoints += o.shadingPoints;
    shadedWavelengths += o.shadedWavelengths;
    refracted += o.refracted;
    heroSplits += o.heroSplits;
    cutByWeight += o.cutByWeight;
    cutByDepth += o.cutByDepth;
    return *this;
  }
};

// One camera sample of a packet: its ray, the ray's closest hit (nullptr for none), its
// wavelengths and its sampler (at the integrator's first dimension).
template <int N>
struct PacketSample {
  const Ray* ray = nullptr;
  const Hit* first = nullptr;
  const SampledWavelengths<N>* w = nullptr;
  Sampler* sampler = nullptr;
};

template <int N>
class Integrator {
 public:
  virtual ~Integrator() = default;
  // Radiance L(λ_i) travelling back along the ray towards its origin. The sampler is positioned
  // at the integrator's first dimension; counters receive the rays traced here.
  virtual SampledSpectrum<N> Li(const Ray& ray, const SampledWavelengths<N>& w, Sampler& sampler,
                                RayCounters& counters) const = 0;
  // The same for a ray whose closest hit the caller has already found (`first`; nullptr when
  // the ray hits nothing), so that it is not traced twice (the renderer's per-surface reduction
  // finds it). Same result as Li; this default traces the ray again, integrators that start
  // with the closest hit override it.
  virtual SampledSpectrum<N> LiFrom(const Ray& ray, const Hit* first, const SampledWavelengths<N>& w, Sampler& sampler,
                                    RayCounters& counters) const {
    (void)first;
    return Li(ray, w, sampler, counters);
  }
  // out[k] = LiFrom(samples[k]) for k < count ≤ kRayPacket (the renderer's packet of camera samples).
  // This default shades them one by one; an integrator that can trace their rays together
  // overrides it (LocalIntegrator: the shadow rays in packets), with the same results up to
  // the order of a sum.
  virtual void LiFromPacket(const PacketSample<N>* samples, int count, SampledSpectrum<N>* out,
                            RayCounters& counters) const {
    for (int k = 0; k < count; ++k)
      out[k] = LiFrom(*samples[k].ray, samples[k].first, *samples[k].w, *samples[k].sampler, counters);
  }
  // Whether LiFrom starts from the hit it is given (then the renderer finds camera rays' hits in
  // packets); false for integrators that trace the camera ray themselves.
  virtual bool startsFromHit() const { return false; }
  // Whether LiFrom of a ray that hits nothing is exactly 0, whatever the wavelengths and the
  // sampler (no background, no fog): the renderer then draws neither for such a camera ray.
  virtual bool missIsBlack() const { return false; }
};

// An integrator from outside the ray tracer's own choice (integrator_factory.h), given in
// RenderOptions::integrators: the renderer then owns camera, pixels, samples and film as for
// every algorithm, and this integrator the illumination. The radiosity solution's final gather
// (spectral/radiosity/final_gather.h) is one. One factory function per supported N.
class IntegratorSource {
 public:
  virtual ~IntegratorSource() = default;
#define SPECTRAL_DETAIL_SOURCE_MAKE(a, n) virtual std::unique_ptr<Integrator<n>> make(std::integral_constant<int, n>) const = 0;
  SPECTRAL_FOR_COUNTS(SPECTRAL_DETAIL_SOURCE_MAKE, _)
#undef SPECTRAL_DETAIL_SOURCE_MAKE
};

}  // namespace spectral
