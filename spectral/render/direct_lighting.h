// The sum over the lights at a surface point, with shadow rays, for every integrator of the
// ray-traced path (and without them for the scan-line path, spectral/raster): what reaches P
// from each light comes from the one light interface (spectral/models/light_sources.h), what the
// surface makes of it from a term the integrator passes (the local models, or Whitted's or
// Hall's light terms). Integrators only choose where to evaluate a model; this file chooses
// which light samples need a shadow ray, and traces them one by one or, for several shading
// points at once, kRayPacket at a time (ShadowPacket).
//
// A light sample gets no shadow ray (counted in RayCounters::shadowSkipped) when it cannot
// contribute: its factor is 0 (outside a spot's cone or a goniometric table's range, behind an
// area light), it is behind the surface (N·L ≤ 0 for the shading or the geometric normal), a
// whole area light lies below the surface's tangent plane, or f(r)·s·peak is below the scene's
// render.light_cutoff (peak: the light's largest spectral value; an area light's cut-off is
// shared among its samples). With SkipOptions::cullLights off, every sample gets its shadow ray
// and everything that reaches P is added (the cut-off too is off): the same image, but for
// what the cut-off drops.
#pragma once
#include <Imath/ImathVec.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "../core/sampled_spectrum.h"
#include "../core/wavelengths.h"
#include "../models/light_sources.h"
#include "../models/shading_context.h"
#include "../scene/scene.h"
#include "embree_scene.h"
#include "integrator.h"
#include "ray.h"
#include "sampler.h"
#include "skip_options.h"

namespace spectral {

// The scene's lights prepared once per integrator.
struct LightSet {
  std::vector<int> ambient, direct;  // indices into Scene::lights
  std::vector<float> peak;           // lightPeak() per scene light
  std::vector<int> sampleCount;      // lightSampleCount() per scene light
  float cutoff = 0.0f;               // render.light_cutoff

  static LightSet make(const Scene& scene) {
    LightSet s;
    s.cutoff = scene.render.lightCutoff;
    for (size_t i = 0; i < scene.lights.size(); ++i) {
      const Light& l = scene.lights[i];
      (l.is<AmbientLight>() ? s.ambient : s.direct).push_back(static_cast<int>(i));
      s.peak.push_back(lightPeak(l));
      s.sampleCount.push_back(lightSampleCount(l));
    }
    return s;
  }

  // Σ E_a(λ) of the ambient lights.
  template <int N>
  SampledSpectrum<N> ambientLight(const Scene& scene, const SampledWavelengths<N>& w) const {
    SampledSpectrum<N> Ea(0.0f);
    for (int j : ambient) Ea += scene.lights[j].intensity.sample(w);
    return Ea;
  }
};

// The surface point as the light loop sees it.
struct LightingPoint {
  Imath::V3f P;   // on the surface
  Imath::V3f Ng;  // unit geometric normal, turned to the side the light must arrive from
  ShadingContext ctx;  // N (shading normal, same side) and A set
};

// Visibility: whether a light sample's shadow segment is clear, an object with
//   bool operator()(const Ray& shadowRay, RayCounters& counters) const;
// or one whose verdict comes later (PacketVisibility, below: kDeferred).
// The ray tracer asks Embree (EmbreeVisibility, one shadow ray counted per call); the scan-line
// path has no shadows (AlwaysVisible: every sample that can contribute is counted as visible,
// no ray is traced). The culling and sampling logic above it is the same for both.
struct EmbreeVisibility {
  const EmbreeScene& geometry;
  bool operator()(const Ray& shadow, RayCounters& counters) const {
    ++counters.shadow;
    return !geometry.occluded(shadow);
  }
};
struct AlwaysVisible {
  bool operator()(const Ray&, RayCounters&) const { return true; }
};

// Shadow rays of several shading points traced together, in Embree's packets
// (EmbreeScene::occludedPacket): what a light sample would bring is computed before its verdict and
// added to its point's sum once its packet is traced. The light loop hands its samples over
// through PacketVisibility; trace() must run before the sums are read.
template <int N>
class ShadowPacket {
 public:
  explicit ShadowPacket(const EmbreeScene& geometry) : geometry_(geometry) {}
  ShadowPacket(const ShadowPacket&) = delete;
  ShadowPacket& operator=(const ShadowPacket&) = delete;
  // *sum += L unless the shadow ray is blocked (decided in trace()).
  void add(const Ray& shadow, const SampledSpectrum<N>& L, SampledSpectrum<N>* sum) {
    rays_[count_] = shadow;
    L_[count_] = L;
    sum_[count_] = sum;
    if (++count_ == kRayPacket) trace();
  }
  void trace() {
    if (count_ == 0) return;
    bool blocked[kRayPacket];
    geometry_.occludedPacket(rays_.data(), count_, blocked);
    for (int k = 0; k < count_; ++k)
      if (!blocked[k]) *sum_[k] += L_[k];
    count_ = 0;
  }

 private:
  const EmbreeScene& geometry_;
  std::array<Ray, kRayPacket> rays_;
  std::array<SampledSpectrum<N>, kRayPacket> L_;
  std::array<SampledSpectrum<N>*, kRayPacket> sum_{};
  int count_ = 0;
};
// The visibility of one shading point whose shadow rays go into a packet: its light samples'
// contributions land in *sum (one shadow ray counted per sample, as EmbreeVisibility counts).
template <int N>
struct PacketVisibility {
  static constexpr bool kDeferred = true;
  ShadowPacket<N>& packet;
  SampledSpectrum<N>* sum;
};
template <class Visibility>
inline constexpr bool defersVisibility = requires { requires Visibility::kDeferred; };

// Term: an object with
//   SampledSpectrum<N> direct(const ShadingContext& withLight, const LightSpectra<N>&) const;
//     the light's contribution before its factor, counted only when the shadow ray is clear;
//   SampledSpectrum<N> unshadowed(const LightSpectra<N>&) const;  // before the factor, no shadow
//   bool hasUnshadowed() const;
//   bool wantsOpenGLColors() const;
template <int N, class Term, class Visibility>
SampledSpectrum<N> sumDirectLightingWith(const Scene& scene, const LightSet& lights, const Visibility& visible,
                                         const LightingPoint& p, const SampledWavelengths<N>& w, Sampler& sampler,
                                         RayCounters& counters, const SkipOptions& skip, const Term& term) {
  SampledSpectrum<N> L(0.0f);
  const float offset = EmbreeScene::rayOffset(p.P);
  const bool unshadowed = term.hasUnshadowed();
  for (int j : lights.direct) {
    const Light& light = scene.lights[j];
    // One visit per light: its type's sampling is then inlined in the loop below.
    light.visit([&]<class Type>(const Type& type) {
      const int n = lights.sampleCount[j];
      constexpr bool extended = Type::kExtended;
      const std::uint32_t dim0 = sampler.dimension();
      if constexpr (extended) sampler.setDimension(dim0 + 2u * static_cast<std::uint32_t>(n));  // fixed, whatever is skipped
      // A whole light below the tangent plane: nothing but OpenGL's unshadowed ambient could come.
      if (skip.cullLights && !unshadowed && !type.canReach(p.P, p.Ng)) {
        counters.shadowSkipped += static_cast<std::uint64_t>(n);
        return;
      }
      const float cutoff = lights.cutoff / static_cast<float>(n);
      bool haveSpectra = false;
      LightSpectra<N> spectra;
      Sampler jitter = sampler;
      jitter.setDimension(dim0);
      for (int k = 0; k < n; ++k) {
        float u0 = 0.5f, u1 = 0.5f;
        if constexpr (extended) {
          u0 = jitter.get1D();
          u1 = jitter.get1D();
        }
        LightSample s;
        if (!type.sample(p.P, k, u0, u1, s)) {
          ++counters.shadowSkipped;
          continue;
        }
        if (unshadowed && s.factor > 0.0f) {
          if (!haveSpectra) spectra = lightSpectra(light, w, term.wantsOpenGLColors()), haveSpectra = true;
          L += term.unshadowed(spectra) * s.factor;
        }
        const ShadingContext lc = p.ctx.withLight(s.L);
        const bool contributes = s.factor > 0.0f && lc.NdotL() > 0.0f && p.Ng.dot(s.L) > 0.0f;
        if (skip.cullLights && (!contributes || s.factor * lights.peak[j] < cutoff)) {
          ++counters.shadowSkipped;
          continue;
        }
        Ray shadow;
        shadow.origin = p.P + offset * p.Ng;
        shadow.dir = s.L;
        shadow.tmin = 0.0f;
        // An area light has no geometry; the segment stops just short of it, so that an emitting
        // shape placed exactly on the light does not shadow it.
        shadow.tmax = std::isinf(s.distance) ? std::numeric_limits<float>::infinity()
                                             : (extended ? s.distance * (1.0f - 1e-4f) : s.distance) - 2.0f * offset;
        if (!(shadow.tmax > 0.0f)) {  // the light sits on the surface
          ++counters.shadowSkipped;
          continue;
        }
        auto brings = [&] {  // what the sample brings when its shadow ray is clear
          if (!haveSpectra) spectra = lightSpectra(light, w, term.wantsOpenGLColors()), haveSpectra = true;
          return term.direct(lc, spectra) * s.factor;
        };
        if constexpr (defersVisibility<Visibility>) {
          ++counters.shadow;
          // One that cannot contribute is traced all the same (the skip is off), as EmbreeVisibility would.
          visible.packet.add(shadow, contributes ? brings() : SampledSpectrum<N>(0.0f), visible.sum);
        } else {
          if (visible(shadow, counters) && contributes) L += brings();
        }
      }
    });
  }
  return L;
}

// The ray tracer's light loop: visibility by Embree's shadow rays.
template <int N, class Term>
SampledSpectrum<N> sumDirectLighting(const Scene& scene, const LightSet& lights, const EmbreeScene& geometry,
                                     const LightingPoint& p, const SampledWavelengths<N>& w, Sampler& sampler,
                                     RayCounters& counters, const SkipOptions& skip, const Term& term) {
  return sumDirectLightingWith<N>(scene, lights, EmbreeVisibility{geometry}, p, w, sampler, counters, skip, term);
}

}  // namespace spectral
