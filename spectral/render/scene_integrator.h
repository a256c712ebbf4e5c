// What every integrator of the ray-traced path that shades a scene holds: the scene, its Embree
// geometry, the skips, the lights prepared once (direct_lighting.h), and fog on the camera ray
// (fog.h). The local integrator (local_integrator.h) and the ray tree of the global models
// (recursive_tracer.h) build on it.
#pragma once
#include "../models/fog.h"
#include "../scene/scene.h"
#include "direct_lighting.h"
#include "embree_scene.h"
#include "integrator.h"
#include "skip_options.h"

namespace spectral {

template <int N>
class SceneIntegrator : public Integrator<N> {
 public:
  // Fog over a distance l from the viewer (+∞ for a ray that hit nothing); L unchanged when the
  // scene has no fog or (with the fog skip) one that changes nothing.
  SampledSpectrum<N> fog(const SampledSpectrum<N>& L, float l, const SampledWavelengths<N>& w, RayCounters& counters) const {
    if (!fogActive_) return L;
    ++counters.fogBlends;
    return applyFog(L, scene_.fog->color.sample(w), fogWeight(*scene_.fog, l));
  }

  bool hasFog() const { return fogActive_; }  // fog() changes L
  const LightSet& lights() const { return lights_; }
  const SkipOptions& skip() const { return skip_; }

 protected:
  // Scene and geometry must outlive the integrator.
  SceneIntegrator(const Scene& scene, const EmbreeScene& geometry, const SkipOptions& skip)
      : scene_(scene),
        geometry_(geometry),
        skip_(skip),
        lights_(LightSet::make(scene)),
        fogActive_(scene.fog.has_value() && (!skip.fog || fogIsActive(*scene.fog))) {}

  const Scene& scene_;
  const EmbreeScene& geometry_;
  SkipOptions skip_;
  LightSet lights_;
  bool fogActive_ = false;
};

}  // namespace spectral
