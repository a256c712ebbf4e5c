// The spectral Monte-Carlo path tracer ("algorithm": "path"): the reference of physical light
// transport for Lambertian surfaces (FORMAT.md, "Physical units"; issue 11). At each hit
//   L = L_e + ∫ (ρ(λ)/π)·L_i(λ, ω)·cos θ dω,
// estimated along one path per camera sample, all N wavelengths of the sample on the same path
// (Lambertian reflection does not disperse, so the path is the same for every λ and only its
// weight β(λ) = Π ρ(λ) differs):
// - BRDF ρ(λ)/π (a material's k_d, textured or not; k_s, k_t and the local model are not used),
//   the next direction drawn from the cosine-weighted hemisphere (density cos θ/π, so β *= ρ);
// - next-event estimation at every hit: one shadow ray to each point-like light (point, spot,
//   directional, goniometric: irradiance E = factor·I(λ)·cos θ, their LightSample) and one to a
//   point drawn uniformly by area on each emitter with an area (path_emitters.h: area lights,
//   radiance M/π, and emitting shapes);
// - an emitter hit by the BRDF-sampled ray adds its L_e too; the two estimates of the same
//   light are combined by multiple importance sampling with the power heuristic (Veach &
//   Guibas 1995): w = p²/(p² + q²) with p, q the two densities in solid angle, so nothing is
//   counted twice. An area light without a stand-in shape has no geometry: rays never find it,
//   and its next-event estimate has weight 1 (it is also invisible to the camera);
// - Russian roulette from render.path.roulette_depth bounces on: continue with probability
//   q = min(1, max_λ β(λ)), β /= q (unbiased);
// - render.max_depth: paths of at most that many bounces (0: emission seen directly; 1: direct
//   light only). Truncation is the one bias: it drops the light of longer paths, in a closed
//   enclosure of reflectance ρ a fraction ρ^(max_depth+1) of the radiance (FORMAT.md,
//   "render.path" has the reference preset's depth, where this is below the noise).
// Ambient lights are not a physical source and are ignored. Random numbers: a fixed block of
// sampler dimensions per bounce (3 + 3 per area emitter), so the image is a pure function of
// (seed, pixel, sample) like every other integrator.
#pragma once
#include <vector>

#include "../core/wavelength_counts.h"
#include "embree_scene.h"
#include "integrator.h"
#include "path_emitters.h"

namespace spectral {

template <int N>
class PathIntegrator : public Integrator<N> {
 public:
  // Scene and geometry must outlive the integrator.
  PathIntegrator(const Scene& scene, const EmbreeScene& geometry);

  SampledSpectrum<N> Li(const Ray& ray, const SampledWavelengths<N>& w, Sampler& sampler,
                        RayCounters& counters) const override;

  const PathEmitters& emitters() const { return emitters_; }

 private:
  SampledSpectrum<N> reflectance(const Hit& hit, const SampledWavelengths<N>& w) const;

  const Scene& scene_;
  const EmbreeScene& geometry_;
  PathEmitters emitters_;
  std::vector<int> pointLights_;  // point, spot, directional, goniometric
  int maxDepth_ = 5, rouletteDepth_ = 3;
  std::uint32_t stride_ = 3;      // sampler dimensions per bounce
};

// The power heuristic (β = 2) of the density a against b; 1 when b is 0.
inline float powerHeuristic(float a, float b) {
  const float a2 = a * a, b2 = b * b;
  return a2 + b2 > 0.0f ? a2 / (a2 + b2) : 1.0f;
}

SPECTRAL_DECLARE_SHADING(PathIntegrator)

}  // namespace spectral
