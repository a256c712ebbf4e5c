#include "final_gather.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "point_lights.h"
#include "spectral/render/cosine_hemisphere.h"
#include "spectral/render/embree_scene.h"

namespace spectral::radiosity {
namespace {

// What the gather reads: the drawn triangles as one mesh in Embree, and per triangle its
// element's reflectance and emitted radiance per side, per vertex the solution's radiance.
struct GatherData {
  Scene mesh;  // one mesh shape: the drawn triangles (EmbreeScene keeps a pointer to it)
  std::unique_ptr<EmbreeScene> geometry;
  std::vector<Imath::V3f> normal;                  // per triangle, its front
  std::vector<float> area;                         // per triangle
  std::vector<BinSpectrum> rho;                    // per triangle
  std::vector<std::array<BinSpectrum, 2>> Le;      // per triangle and side: emitted radiance
  struct Emitter {
    int triangle = 0, side = 0;
    double probability = 0.0;  // of being chosen: its share of the emitted power
  };
  std::vector<Emitter> emitters;
  std::vector<double> emitterCdf;  // by power, last = 1
  std::vector<int> emitterOf;      // per triangle and side (2·t + side): its emitter, or −1
  int rays = 16;
  std::unique_ptr<PointLights> lights;
  DisplaySolution display;  // the drawn triangles' vertices and their radiances
  // The solid-angle density at which emitter k is sampled from x towards a point at distance r
  // seen under cos θ_y: (probability / area)·r²/cos θ_y.
  double emitterPdf(size_t k, double r2, double cosY) const {
    const Emitter& e = emitters[k];
    return e.probability / area[static_cast<size_t>(e.triangle)] * r2 / cosY;
  }
};

template <int N>
class GatherIntegrator : public Integrator<N> {
 public:
  explicit GatherIntegrator(std::shared_ptr<const GatherData> d) : d_(std::move(d)) {}

  SampledSpectrum<N> Li(const Ray& ray, const SampledWavelengths<N>& w, Sampler& sampler, RayCounters& counters) const override {
    SampledSpectrum<N> L(0.0f);
    Hit h;
    if (!d_->geometry->intersect(ray, h)) return L;
    const auto t = static_cast<size_t>(h.prim);
    const bool front = ray.dir.dot(d_->normal[t]) < 0.0f;
    const int side = front ? 0 : 1;
    const Imath::V3f n = front ? d_->normal[t] : -d_->normal[t];
    std::array<int, N> bin{};
    for (int i = 0; i < N; ++i) bin[static_cast<size_t>(i)] = binOf(w.lambda[static_cast<size_t>(i)]);
    for (int i = 0; i < N; ++i) L[i] = d_->Le[t][static_cast<size_t>(side)][static_cast<size_t>(bin[static_cast<size_t>(i)])];
    const BinSpectrum& rho = d_->rho[t];
    if (!(*std::max_element(rho.begin(), rho.end()) > 0.0f)) return L;
    ++counters.shadingPoints;
    const Imath::V3f x = h.P + n * EmbreeScene::rayOffset(h.P);
    const int M = d_->rays;
    SampledSpectrum<N> direct(0.0f), indirect(0.0f);
    for (int m = 0; m < M; ++m) {
      // Direct: an emitter side by power, a point uniform on it.
      if (!d_->emitters.empty()) {
        const float u = sampler.get1D();
        const auto [u1, u2] = sampler.get2D();
        const size_t k = std::min(
            static_cast<size_t>(std::lower_bound(d_->emitterCdf.begin(), d_->emitterCdf.end(), static_cast<double>(u)) -
                                d_->emitterCdf.begin()),
            d_->emitters.size() - 1);
        const auto& e = d_->emitters[k];
        const double pk = e.probability;
        const auto et = static_cast<size_t>(e.triangle);
        const auto& tri = d_->mesh.shapes[0].triangles[et];
        const Imath::V3f& a = d_->mesh.shapes[0].positions[static_cast<size_t>(tri[0])];
        const Imath::V3f& b = d_->mesh.shapes[0].positions[static_cast<size_t>(tri[1])];
        const Imath::V3f& c = d_->mesh.shapes[0].positions[static_cast<size_t>(tri[2])];
        const float su = std::sqrt(u1);
        const Imath::V3f y = (1.0f - su) * a + su * (1.0f - u2) * b + su * u2 * c;
        const Imath::V3f ne = e.side == 0 ? d_->normal[et] : -d_->normal[et];
        Imath::V3f dv = y - x;
        const float r2 = dv.length2();
        if (r2 > 0.0f && pk > 0.0) {
          const float r = std::sqrt(r2);
          dv /= r;
          const float cx = n.dot(dv), cy = -ne.dot(dv);
          if (cx > 0.0f && cy > 0.0f) {
            Ray s;
            s.origin = x;
            s.dir = dv;
            s.tmax = r * (1.0f - 1e-4f);
            ++counters.shadow;
            if (!d_->geometry->occluded(s)) {
              // Power heuristic against the cosine-weighted gather ray that could have found y.
              const double pl = d_->emitterPdf(k, r2, cy), pc = cx / std::numbers::pi;
              const double wl = pl * pl / (pl * pl + pc * pc);
              const float g = static_cast<float>(cx * cy / r2 * d_->area[et] / pk * wl);
              for (int i = 0; i < N; ++i)
                direct[i] += g * d_->Le[et][static_cast<size_t>(e.side)][static_cast<size_t>(bin[static_cast<size_t>(i)])];
            }
          }
        }
      }
      // Indirect: a cosine-weighted direction, the solution's reflected radiance where it lands.
      const auto [v0, v1] = sampler.get2D();
      Ray g;
      g.origin = x;
      g.dir = cosineHemisphere(n, v0, v1);
      ++counters.secondary;
      Hit hy;
      if (!d_->geometry->intersect(g, hy)) continue;
      const auto ty = static_cast<size_t>(hy.prim);
      const bool fy = g.dir.dot(d_->normal[ty]) < 0.0f;
      // An emitter found by the gather ray: its share of the direct light (the power heuristic's
      // other half), (ρ/π)·L_e·cos θ_x·w/(cos θ_x/π) = ρ·L_e·w.
      const int ek = d_->emitterOf[2 * ty + (fy ? 0 : 1)];
      if (ek >= 0) {
        const float cy = std::fabs(g.dir.dot(d_->normal[ty])), cx = g.dir.dot(n);
        if (cy > 0.0f && cx > 0.0f) {
          const double pl = d_->emitterPdf(static_cast<size_t>(ek), static_cast<double>(hy.t) * hy.t, cy),
                       pc = cx / std::numbers::pi;
          const float wc = static_cast<float>(pc * pc / (pl * pl + pc * pc));
          for (int i = 0; i < N; ++i)
            direct[i] += static_cast<float>(std::numbers::pi) * wc *
                         d_->Le[ty][fy ? 0 : 1][static_cast<size_t>(bin[static_cast<size_t>(i)])];
        }
      }
      const auto& tri = d_->mesh.shapes[0].triangles[ty];
      const std::vector<BinSpectrum>& vr = fy ? d_->display.front : d_->display.back;
      const float wy = 1.0f - hy.u - hy.v;
      for (int i = 0; i < N; ++i) {
        const auto bb = static_cast<size_t>(bin[static_cast<size_t>(i)]);
        const float Lsol = wy * vr[static_cast<size_t>(tri[0])][bb] + hy.u * vr[static_cast<size_t>(tri[1])][bb] +
                           hy.v * vr[static_cast<size_t>(tri[2])][bb];
        indirect[i] += std::max(0.0f, Lsol - d_->Le[ty][fy ? 0 : 1][bb]);
      }
    }
    // The point-like lights: their irradiance at x, with shadow rays.
    BinSpectrum Ed{};
    if (!d_->lights->empty())
      Ed = d_->lights->irradiance(x, n, [&](const Imath::V3f& p, const Imath::V3f& dir, float distance) {
        Ray s;
        s.origin = p;
        s.dir = dir;
        s.tmax = distance;
        ++counters.shadow;
        return !d_->geometry->occluded(s);
      });
    for (int i = 0; i < N; ++i) {
      const float r = rho[static_cast<size_t>(bin[static_cast<size_t>(i)])];
      direct[i] += static_cast<float>(M) * Ed[static_cast<size_t>(bin[static_cast<size_t>(i)])];  // (÷ M·π below)
      // (ρ/π)·(direct estimate) + (ρ/π)·π·(mean of the cosine-weighted samples)
      L[i] += r * (direct[i] / (static_cast<float>(std::numbers::pi) * static_cast<float>(M)) + indirect[i] / static_cast<float>(M));
    }
    return L;
  }

 private:
  std::shared_ptr<const GatherData> d_;
};

class GatherSource : public IntegratorSource {
 public:
  explicit GatherSource(std::shared_ptr<const GatherData> d) : d_(std::move(d)) {}
#define SPECTRAL_DETAIL_GATHER_MAKE(a, n) \
  std::unique_ptr<Integrator<n>> make(std::integral_constant<int, n>) const override { return std::make_unique<GatherIntegrator<n>>(d_); }
  SPECTRAL_FOR_COUNTS(SPECTRAL_DETAIL_GATHER_MAKE, _)
#undef SPECTRAL_DETAIL_GATHER_MAKE

 private:
  std::shared_ptr<const GatherData> d_;
};

}  // namespace

std::shared_ptr<const IntegratorSource> finalGather(const Scene& scene, const ElementMesh& mesh, const DisplaySolution& display,
                                                    int gatherRays) {
  auto d = std::make_shared<GatherData>();
  d->lights = std::make_unique<PointLights>(scene);
  d->display = display;
  d->rays = std::max(1, gatherRays);
  if (display.elementOf.size() != display.triangles.size() || display.triangles.empty())
    throw std::invalid_argument("radiosity: the final gather needs the drawn elements of a solve (none given)");
  Shape s;
  s.type = s.sourceType = ShapeType::Mesh;
  s.name = "radiosity elements";
  s.material = 0;
  s.positions.assign(display.vertices.begin(), display.vertices.end());
  s.triangles = display.triangles;
  std::vector<double> power;
  for (size_t t = 0; t < display.triangles.size(); ++t) {
    const auto e = static_cast<size_t>(display.elementOf[t]);
    const Element& el = mesh.elements[e];
    d->normal.push_back(el.normal);
    d->area.push_back(el.area);
    d->rho.push_back(mesh.rho[e]);
    std::array<BinSpectrum, 2> le{};
    for (size_t side = 0; side < 2; ++side) {
      for (int b = 0; b < kBins; ++b)
        le[side][static_cast<size_t>(b)] = mesh.emit[e][side][static_cast<size_t>(b)] / static_cast<float>(std::numbers::pi);
      const double p = binIntegral(le[side]) * el.area;
      if (p > 0.0) {
        d->emitters.push_back({static_cast<int>(t), static_cast<int>(side)});
        power.push_back(p);
      }
    }
    d->Le.push_back(le);
  }
  double total = 0.0;
  for (double p : power) d->emitterCdf.push_back(total += p);
  for (double& c : d->emitterCdf) c /= total;
  d->emitterOf.assign(2 * s.triangles.size(), -1);
  for (size_t k = 0; k < d->emitters.size(); ++k) {
    auto& e = d->emitters[k];
    e.probability = power[k] / total;
    d->emitterOf[2 * static_cast<size_t>(e.triangle) + static_cast<size_t>(e.side)] = static_cast<int>(k);
  }
  d->mesh.shapes.push_back(std::move(s));
  d->mesh.materials.emplace_back();
  d->geometry = std::make_unique<EmbreeScene>(d->mesh);
  return std::make_shared<GatherSource>(std::move(d));
}

}  // namespace spectral::radiosity
