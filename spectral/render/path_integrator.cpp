#include "path_integrator.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "../models/area_emitter.h"
#include "../models/light_sources.h"
#include "../models/texture_lookup.h"
#include "cosine_hemisphere.h"
#include "surface_uv.h"

namespace spectral {

namespace {

bool finite(const Imath::V3f& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

template <int N>
PathIntegrator<N>::PathIntegrator(const Scene& scene, const EmbreeScene& geometry)
    : scene_(scene), geometry_(geometry), emitters_(scene) {
  for (size_t i = 0; i < scene.lights.size(); ++i)
    if (pathSamplesAsPoint(scene.lights[i])) pointLights_.push_back(static_cast<int>(i));
  maxDepth_ = scene.render.maxDepth;
  rouletteDepth_ = scene.render.path.rouletteDepth;
  stride_ = 3u + 3u * static_cast<std::uint32_t>(emitters_.all().size());
}

template <int N>
SampledSpectrum<N> PathIntegrator<N>::reflectance(const Hit& hit, const SampledWavelengths<N>& w) const {
  const Shape& s = scene_.shapes[static_cast<size_t>(hit.shape)];
  const Material& m = scene_.materials[static_cast<size_t>(s.material)];
  if (m.kdTexture) {
    const Imath::V2f uv = surfaceUV(s, hit);
    return textureValue(*m.kdTexture, uv.x, uv.y, w);
  }
  return m.kd.sample(w);
}

template <int N>
SampledSpectrum<N> PathIntegrator<N>::Li(const Ray& cameraRay, const SampledWavelengths<N>& w, Sampler& sampler,
                                         RayCounters& counters) const {
  constexpr float kInvPi = std::numbers::inv_pi_v<float>;
  SampledSpectrum<N> L(0.0f), beta(1.0f);
  const std::uint32_t dim0 = sampler.dimension();
  const std::vector<PathEmitter>& emitters = emitters_.all();
  Ray ray = cameraRay;
  float bsdfPdf = 0.0f;  // solid-angle density of the direction that led to this hit (0: camera)
  for (int depth = 0;; ++depth) {
    Hit hit;
    if (!geometry_.intersect(ray, hit)) break;
    ++counters.shadingPoints;
    counters.shadedWavelengths += N;
    const Imath::V3f wo = -ray.dir;

    // Emission found by the ray: all of it from the camera, its MIS share after a bounce.
    if (const int e = emitters_.ofShape(hit.shape); e >= 0) {
      const PathEmitter& em = emitters[static_cast<size_t>(e)];
      const Imath::V3f front = emitters_.frontNormal(e, hit.Ng);
      const SampledSpectrum<N> Le = em.radiance(front, wo, w);
      if (!Le.isZero()) {
        float weight = 1.0f;
        if (depth > 0 && em.sampled()) {
          const float cosQ = std::fabs(front.dot(wo));
          const float lightPdf = cosQ > 0.0f ? hit.t * hit.t / (cosQ * em.area) : 0.0f;
          weight = powerHeuristic(bsdfPdf, lightPdf);
        }
        L += beta * Le * weight;
      }
    }
    if (depth >= maxDepth_) {
      ++counters.cutByDepth;
      break;
    }
    const SampledSpectrum<N> rho = reflectance(hit, w);
    if (!(rho.maxValue() > 0.0f)) break;

    // The side the ray arrived on.
    Imath::V3f Ng = hit.Ng, Ns = hit.Ns;
    if (Ng.dot(wo) < 0.0f) Ng = -Ng, Ns = -Ns;
    const float offset = EmbreeScene::rayOffset(hit.P);
    const Imath::V3f origin = hit.P + offset * Ng;
    const SampledSpectrum<N> f = rho * kInvPi;
    const std::uint32_t base = dim0 + static_cast<std::uint32_t>(depth) * stride_;

    // Next-event estimation: point-like lights (no area: no MIS).
    for (int j : pointLights_) {
      const Light& light = scene_.lights[static_cast<size_t>(j)];
      LightSample s;
      if (!sampleLight(light, hit.P, 0, 0.5f, 0.5f, s) || !(s.factor > 0.0f)) continue;
      const float cosP = Ns.dot(s.L);
      if (!(cosP > 0.0f) || !(Ng.dot(s.L) > 0.0f)) continue;
      Ray shadow;
      shadow.origin = origin;
      shadow.dir = s.L;
      shadow.tmax = std::isinf(s.distance) ? std::numeric_limits<float>::infinity() : s.distance - 2.0f * offset;
      if (!(shadow.tmax > 0.0f)) continue;
      ++counters.shadow;
      if (geometry_.occluded(shadow)) continue;
      L += beta * f * light.intensity.sample(w) * (s.factor * cosP);
    }
    // Next-event estimation: one point on each emitter with an area.
    for (size_t e = 0; e < emitters.size(); ++e) {
      const PathEmitter& em = emitters[e];
      if (!em.sampled()) continue;
      sampler.setDimension(base + 3u + 3u * static_cast<std::uint32_t>(e));
      const float u0 = sampler.get1D(), u1 = sampler.get1D(), u2 = sampler.get1D();
      Imath::V3f Q, n;
      emitters_.sample(static_cast<int>(e), u0, u1, u2, Q, n);
      const Imath::V3f d = Q - hit.P;
      const float dist2 = d.length2();
      if (!(dist2 > 0.0f) || !std::isfinite(dist2)) continue;
      const float dist = std::sqrt(dist2);
      const Imath::V3f wi = d / dist;
      const float cosP = Ns.dot(wi);
      if (!(cosP > 0.0f) || !(Ng.dot(wi) > 0.0f)) continue;
      const float cosQ = std::fabs(n.dot(wi));
      if (!(cosQ > 0.0f)) continue;
      const SampledSpectrum<N> Le = em.radiance(n, -wi, w);
      if (Le.isZero()) continue;
      Ray shadow;
      shadow.origin = origin;
      shadow.dir = wi;
      // Stops short of the emitter, whose own surface (or stand-in) would block it.
      shadow.tmax = dist * (1.0f - 1e-4f) - 2.0f * offset;
      if (!(shadow.tmax > 0.0f)) continue;
      ++counters.shadow;
      if (geometry_.occluded(shadow)) continue;
      const float lightPdf = dist2 / (cosQ * em.area);
      const float weight = em.shape >= 0 ? powerHeuristic(lightPdf, cosP * kInvPi) : 1.0f;
      if (!std::isfinite(lightPdf) || !(lightPdf > 0.0f)) continue;
      L += beta * f * Le * (cosP * weight / lightPdf);
    }

    // The next direction: cosine-weighted, so f·cos θ/pdf = ρ.
    sampler.setDimension(base);
    const float u0 = sampler.get1D(), u1 = sampler.get1D(), ur = sampler.get1D();
    const Imath::V3f wi = cosineHemisphere(Ns, u0, u1);
    const float cosP = Ns.dot(wi);
    if (!finite(wi) || !(cosP > 0.0f) || !(Ng.dot(wi) > 0.0f)) break;
    beta *= rho;
    bsdfPdf = cosP * kInvPi;
    if (depth + 1 >= rouletteDepth_) {
      const float q = std::min(1.0f, beta.maxValue());
      if (!(ur < q)) break;
      beta /= q;
    }
    ray = Ray{};
    ray.origin = origin;
    ray.dir = wi;
    ++counters.secondary;
  }
  return L;
}

SPECTRAL_INSTANTIATE_SHADING(PathIntegrator)

}  // namespace spectral
