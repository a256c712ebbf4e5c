// The sources of the path tracer (path_integrator.h) that have an area: what next-event
// estimation samples and what a BSDF-sampled ray can hit (FORMAT.md, "Physical units";
// scene/physical_sources.h). One emitter per area light of the scene (radiance M(λ)/π on its
// front, both faces if two_sided; its stand-in shape, if any, is that same emitter) and one per
// shape whose material emits and that stands in for nothing (radiance `emission` from the
// shape's front: edge1 × edge2 for quads, the winding for triangles, outward for spheres).
// Points are sampled uniformly by area over the emitter (a mesh's triangles chosen by area), so
// the area density is 1/A everywhere on it. An emitting plane has no finite area: it is never
// sampled (density 0) and is found by the BSDF-sampled rays alone.
#pragma once
#include <Imath/ImathVec.h>

#include <vector>

#include "../core/sampled_spectrum.h"
#include "../core/wavelengths.h"
#include "../scene/scene.h"

namespace spectral {

// Whether the path tracer samples the light as a point of its own (point, spot, directional,
// goniometric: no area, one shadow ray per vertex); an area light is a PathEmitter instead, and
// ambient light is not a physical source.
inline bool pathSamplesAsPoint(const Light& l) { return !l.is<AmbientLight>() && !l.is<AreaLight>(); }

struct PathEmitter {
  enum class Kind { AreaLight, Quad, Mesh, Sphere, Plane };
  Kind kind = Kind::Quad;
  int light = -1;          // index into Scene::lights (AreaLight)
  int shape = -1;          // index into Scene::shapes (the emitting shape, or the stand-in)
  const Spectrum* spectrum = nullptr;  // M(λ) of the light, or the material's emission
  float scale = 1.0f;      // 1/π for an area light (radiance M/π), 1 for a material's emission
  bool twoSided = false;
  float area = 0.0f;       // total; 0: not sampled (planes)
  std::vector<float> cdf;  // Mesh: cumulative triangle areas / area

  bool sampled() const { return area > 0.0f; }
  // Emitted radiance towards the unit direction wo (pointing away from the surface) at a point
  // whose front normal is n; 0 from the back of a one-sided emitter.
  template <int N>
  SampledSpectrum<N> radiance(const Imath::V3f& n, const Imath::V3f& wo, const SampledWavelengths<N>& w) const {
    const float c = n.dot(wo);
    if (!(c > 0.0f) && !(twoSided && c < 0.0f)) return SampledSpectrum<N>(0.0f);
    return spectrum->sample(w) * scale;
  }
};

class PathEmitters {
 public:
  explicit PathEmitters(const Scene& scene);

  const std::vector<PathEmitter>& all() const { return emitters_; }
  // The emitter a hit on the shape belongs to (its own, or the area light it stands in for), −1
  // when the shape emits nothing.
  int ofShape(int shape) const { return shape >= 0 && shape < static_cast<int>(byShape_.size()) ? byShape_[shape] : -1; }
  // The front normal of emitter e at a hit on its shape with geometric normal Ng: the light's
  // normal for an area light's stand-in, Ng itself otherwise.
  Imath::V3f frontNormal(int e, const Imath::V3f& Ng) const;
  // A point of emitter e uniform by area from (u0, u1, u2) ∈ [0, 1)³, and its unit front normal.
  void sample(int e, float u0, float u1, float u2, Imath::V3f& Q, Imath::V3f& n) const;

 private:
  const Scene& scene_;
  std::vector<PathEmitter> emitters_;
  std::vector<int> byShape_;
};

}  // namespace spectral
