#include "recursive_tracer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "../core/vector_length.h"
#include "../models/ambient.h"
#include "../models/beer.h"
#include "../models/refraction.h"
#include "../models/shading_context.h"
#include "../models/transparency.h"
#include "surface_uv.h"

namespace spectral {

namespace {

// The refracted direction of A through the surface with normals Ns (shading) and Ng (geometric),
// both on A's side: with the shading normal, unless that would send the ray back to A's side
// (interpolated normals near a silhouette), then with the geometric one. False: total reflection.
bool refractedDirection(const Imath::V3f& A, const Imath::V3f& Ns, const Imath::V3f& Ng, float eta, Imath::V3f& T) {
  if (refract(A, Ns, eta, T) && T.dot(Ng) < 0.0f) return true;
  return refract(A, Ng, eta, T) && T.dot(Ng) < 0.0f;
}

}  // namespace

template <int N>
RecursiveTracer<N>::RecursiveTracer(const Scene& scene, const EmbreeScene& geometry, const SkipOptions& skip)
    : SceneIntegrator<N>(scene, geometry, skip),
      maxDepth_(scene.render.maxDepth),
      threshold_(scene.render.threshold),
      dispersion_(scene.render.dispersion) {}

template <int N>
SampledSpectrum<N> RecursiveTracer<N>::Li(const Ray& ray, const SampledWavelengths<N>& w, Sampler& sampler,
                                          RayCounters& counters) const {
  Hit hit;
  return LiFrom(ray, geometry_.intersect(ray, hit) ? &hit : nullptr, w, sampler, counters);
}

template <int N>
SampledSpectrum<N> RecursiveTracer<N>::LiFrom(const Ray& ray, const Hit* first, const SampledWavelengths<N>& w,
                                              Sampler& sampler, RayCounters& counters) const {
  Branch b;
  b.wl = w;
  const Arrival a = traceFrom(ray, first, b, sampler, counters);
  return this->fog(a.L, a.distance, w, counters);
}

template <int N>
typename RecursiveTracer<N>::Arrival RecursiveTracer<N>::trace(const Ray& ray, const Branch& b, Sampler& sampler,
                                                               RayCounters& counters) const {
  Hit hit;
  return traceFrom(ray, geometry_.intersect(ray, hit) ? &hit : nullptr, b, sampler, counters);
}

template <int N>
typename RecursiveTracer<N>::Arrival RecursiveTracer<N>::traceFrom(const Ray& ray, const Hit* first, const Branch& b,
                                                                   Sampler& sampler, RayCounters& counters) const {
  Arrival a;
  a.medium = b.media.top();
  if (!first) {
    a.distance = std::numeric_limits<float>::infinity();
    return a;  // the background is black
  }
  const Hit& hit = *first;
  a.distance = hit.t * vectorLength(ray.dir);
  SampledSpectrum<N> att(1.0f);
  if (a.medium >= 0 && scene_.materials[a.medium].optics.hasAbsorption())
    att = beerTransmittance(absorptionOf(a.medium, b.wl), a.distance);
  Branch here = b;
  here.beta *= att;
  a.L = shadeHit(ray, hit, here, sampler, counters) * att;
  return a;
}

template <int N>
SampledSpectrum<N> RecursiveTracer<N>::indexOf(int medium, const SampledWavelengths<N>& wl) const {
  if (medium < 0) return SampledSpectrum<N>(1.0f);
  const Material& m = scene_.materials[medium];
  return m.hasIor ? m.ior.sampleN(wl) : SampledSpectrum<N>(1.0f);
}
template <int N>
SampledSpectrum<N> RecursiveTracer<N>::absorptionOf(int medium, const SampledWavelengths<N>& wl) const {
  return medium < 0 ? SampledSpectrum<N>(0.0f) : scene_.materials[medium].optics.absorption.sample(wl);
}
template <int N>
SampledSpectrum<N> RecursiveTracer<N>::filterROf(int medium, const SampledWavelengths<N>& wl) const {
  return medium < 0 ? SampledSpectrum<N>(1.0f) : scene_.materials[medium].optics.filterR.sample(wl);
}
template <int N>
SampledSpectrum<N> RecursiveTracer<N>::filterTOf(int medium, const SampledWavelengths<N>& wl) const {
  return medium < 0 ? SampledSpectrum<N>(1.0f) : scene_.materials[medium].optics.filterT.sample(wl);
}

template <int N>
typename RecursiveTracer<N>::Interface RecursiveTracer<N>::interfaceAt(const Ray& ray, const Hit& hit,
                                                                       const Branch& b) const {
  Interface s;
  s.material = scene_.shapes[hit.shape].material;
  s.mat = &scene_.materials[s.material];
  s.P = hit.P;
  s.A = reversedUnit(ray.dir);
  s.entering = hit.Ng.dot(ray.dir) < 0.0f;
  s.Ng = s.entering ? hit.Ng : -hit.Ng;
  s.Ns = s.entering ? hit.Ns : -hit.Ns;
  if (!(s.Ns.dot(s.A) > 0.0f)) s.Ns = s.Ng;  // an interpolated normal facing away from the viewer
  s.offset = EmbreeScene::rayOffset(hit.P);
  const int inside = b.media.top();
  s.farMedia = b.media;
  if (!s.mat->optics.transmits()) {
    // Opaque surfaces are two-sided and have no interior: the far side is the surface itself.
    s.nView = indexOf(inside, b.wl);
    s.nFar = indexOf(s.material, b.wl);
  } else if (s.entering) {
    s.nView = indexOf(inside, b.wl);
    s.farMedia = b.media.entered(s.material);
    s.nFar = indexOf(s.material, b.wl);
  } else {
    // Leaving the object's medium: the ray is in it (or, when the stack does not know it, e.g.
    // an open surface met from behind first, it is taken to be).
    if (b.media.contains(s.material)) {
      s.nView = indexOf(inside, b.wl);
      s.farMedia = b.media.left(s.material);
    } else {
      s.nView = indexOf(s.material, b.wl);
    }
    s.nFar = indexOf(s.farMedia.top(), b.wl);
  }
  return s;
}

template <int N>
int RecursiveTracer<N>::refractions(const Interface& s, const Branch& b, std::array<Refraction, N>& out) const {
  const SampledSpectrum<N> eta = s.nView / s.nFar;
  // One refracted ray along wavelength `lane`'s direction, for child branch wavelength `childLane`.
  auto one = [&](int lane, int childLane, Refraction& r) {
    r.split = childLane >= 0 && b.lane < 0;
    Imath::V3f T(0.0f);
    if (!refractedDirection(s.A, s.Ns, s.Ng, eta[lane], T)) {
      r.tir = true;
      return;
    }
    r.tir = false;
    r.ray.origin = s.P - s.offset * s.Ng;
    r.ray.dir = T;
    r.child = b;
    r.child.depth = b.depth + 1;
    r.child.media = s.farMedia;
    r.child.lane = childLane;
  };
  if (b.lane >= 0 || N == 1) {  // one wavelength: it alone decides
    one(std::max(b.lane, 0), b.lane, out[0]);
    return 1;
  }
  bool dispersive = false;
  for (int i = 1; i < N; ++i) dispersive = dispersive || eta[i] != eta[0];
  if (!dispersive && skip_.dispersion) {  // every wavelength alike: one path for all
    one(0, -1, out[0]);
    return 1;
  }
  if (dispersion_ == DispersionMode::Hero) {
    Refraction& r = out[0];
    SampledWavelengths<N> wl = b.wl;
    wl.terminateSecondary();
    for (int i = 0; i < N; ++i) r.splitWeight[i] = wl.pdf[i] > 0.0f ? b.wl.pdf[i] / wl.pdf[i] : 0.0f;
    one(0, 0, r);
    r.child.wl = wl;
    return 1;
  }
  for (int i = 0; i < N; ++i) {
    out[i].splitWeight = SampledSpectrum<N>(0.0f);
    out[i].splitWeight[i] = 1.0f;
    one(i, i, out[i]);
  }
  return N;
}

template <int N>
SurfaceCoefficients<N> RecursiveTracer<N>::coefficientsAt(const Hit& hit, const Material& m,
                                                          const SampledWavelengths<N>& wl) const {
  if (m.kaTexture || m.kdTexture) {
    const Imath::V2f uv = surfaceUV(scene_.shapes[hit.shape], hit);
    return SurfaceCoefficients<N>::at(m, wl, uv.x, uv.y);
  }
  return SurfaceCoefficients<N>::at(m, wl);
}

template <int N>
SampledSpectrum<N> RecursiveTracer<N>::transparency(const Interface& s, const Ray& incoming, const Branch& b,
                                                    const SampledSpectrum<N>& I1, Sampler& sampler,
                                                    RayCounters& counters) const {
  const MaterialOptics& o = s.mat->optics;
  Branch child = b;
  child.depth = b.depth + 1;
  Arrival behind;
  const Ray ray = continuedRay(s, incoming);
  switch (o.transparency) {
    case TransparencyMode::Interpolated: {
      const SampledSpectrum<N> I2 =
          spawn(ray, child, SampledSpectrum<N>(o.ktMean), false, false, sampler, counters, behind) ? behind.L
                                                                                                  : SampledSpectrum<N>(0.0f);
      return interpolatedTransparency(o.ktMean, I1, I2);
    }
    case TransparencyMode::Filtered: {
      const SampledSpectrum<N> kt = o.kt.sample(b.wl);
      const SampledSpectrum<N> I2 =
          spawn(ray, child, kt, false, false, sampler, counters, behind) ? behind.L : SampledSpectrum<N>(0.0f);
      return filteredTransparency(kt, I1, I2);
    }
    case TransparencyMode::ScreenDoor: {
      if (!screenDoorShowsBehind(o.ktMean, sampler.pixelX(), sampler.pixelY())) return I1;
      return spawn(ray, child, SampledSpectrum<N>(1.0f), false, false, sampler, counters, behind) ? behind.L
                                                                                                 : SampledSpectrum<N>(0.0f);
    }
    case TransparencyMode::None: break;
  }
  return I1;
}

template <int N>
Ray RecursiveTracer<N>::reflectedRay(const Interface& s) const {
  Imath::V3f R = reflect(s.A, s.Ns);
  if (!(R.dot(s.Ng) > 0.0f)) R = reflect(s.A, s.Ng);
  Ray r;
  r.origin = s.P + s.offset * s.Ng;
  r.dir = R.normalized();
  return r;
}

template <int N>
Ray RecursiveTracer<N>::continuedRay(const Interface& s, const Ray& incoming) const {
  Ray r;
  r.origin = s.P - s.offset * s.Ng;
  r.dir = incoming.dir.normalized();
  return r;
}

template <int N>
bool RecursiveTracer<N>::spawn(const Ray& ray, Branch child, const SampledSpectrum<N>& c, bool forced, bool transmitted,
                               Sampler& sampler, RayCounters& counters, Arrival& out) const {
  if (child.depth > maxDepth_) {
    ++counters.cutByDepth;
    return false;
  }
  const SampledSpectrum<N> beta = child.beta * c;
  if (!(beta.average() > threshold_) && !forced) {
    ++counters.cutByWeight;
    return false;
  }
  child.beta = beta;
  ++counters.secondary;
  if (transmitted) ++counters.refracted;
  out = child.lane >= 0 && oneLane_ ? traceOneLane(ray, child, sampler, counters) : trace(ray, child, sampler, counters);
  return true;
}

template <int N>
void RecursiveTracer<N>::setOneLane(std::unique_ptr<RecursiveTracer<1>> tracer) {
  // W = (1/N)·Σ β_i·c_i has one non-zero term in such a branch: the same test at N = 1 is β·c > N·threshold.
  // (Depth and dispersion mode it has from the same scene.)
  tracer->threshold_ = threshold_ * static_cast<float>(N);
  oneLane_ = std::move(tracer);
}

template <int N>
typename RecursiveTracer<N>::Arrival RecursiveTracer<N>::traceOneLane(const Ray& ray, const Branch& b, Sampler& sampler,
                                                                      RayCounters& counters) const {
  const int i = b.lane;
  typename RecursiveTracer<1>::Branch one;
  one.depth = b.depth;
  one.media = b.media;
  one.wl.lambda[0] = b.wl.lambda[i];
  one.wl.pdf[0] = b.wl.pdf[i];
  one.beta = SampledSpectrum<1>(b.beta[i]);
  one.lane = 0;
  const typename RecursiveTracer<1>::Arrival a = oneLane_->trace(ray, one, sampler, counters);
  Arrival out;  // L is 0 but at lane i
  out.L[i] = a.L[0];
  out.distance = a.distance;
  out.medium = a.medium;
  return out;
}

template <int N>
std::vector<typename RecursiveTracer<N>::ChainVertex> RecursiveTracer<N>::transmittedChain(
    const Ray& ray, const SampledWavelengths<N>& w, int lane, int maxVertices) const {
  std::vector<ChainVertex> chain;
  Branch b;
  b.wl = w;
  Ray r = ray;
  for (int v = 0; v < maxVertices; ++v) {
    Hit hit;
    if (!geometry_.intersect(r, hit)) break;
    const Interface s = interfaceAt(r, hit, b);
    ChainVertex cv;
    cv.P = hit.P;
    cv.shape = hit.shape;
    cv.entering = s.entering;
    if (!s.mat->optics.transmits()) {
      chain.push_back(cv);
      break;
    }
    Imath::V3f T(0.0f);
    if (refractedDirection(s.A, s.Ns, s.Ng, s.nView[lane] / s.nFar[lane], T)) {
      r.origin = s.P - s.offset * s.Ng;
      r.dir = T;
      b.media = s.farMedia;
    } else {
      cv.tir = true;
      r = reflectedRay(s);
    }
    cv.dirOut = r.dir;
    chain.push_back(cv);
  }
  return chain;
}

template <int N>
typename RecursiveTracer<N>::Shading RecursiveTracer<N>::beginShading(const Ray& ray, const Hit& hit, const Branch& b,
                                                                      RayCounters& counters) const {
  Shading sh{interfaceAt(ray, hit, b), {}, SampledSpectrum<N>(0.0f)};
  ++counters.shadingPoints;
  counters.shadedWavelengths += N;
  sh.c = coefficientsAt(hit, *sh.s.mat, b.wl);
  sh.L = sh.c.emission + ambient(sh.c.ka, lights_.ambientLight(scene_, b.wl));
  return sh;
}

SPECTRAL_INSTANTIATE_SHADING(RecursiveTracer)

}  // namespace spectral
