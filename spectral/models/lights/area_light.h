// Area light (spectral/models/README.md, "Area lights"): a one- or two-sided Lambertian emitter
// of exitance M(λ) (area_emitter.h), a quad or a disc, sampled at a stratified grid of points per
// shading point (soft shadows). Sample k brings cos θ_Q·ΔA/(π·r²) of M(λ) from its point Q.
// Scene file: {"type": "area", "shape": "quad" (corner, edge1, edge2; it emits towards
// edge1 × edge2) | "disc" (center, normal, radius), "M", "samples", "two_sided"}.
#pragma once
#include <Imath/ImathVec.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <variant>

#include "../area_emitter.h"
#include "light_parsing.h"
#include "light_sample.h"

namespace spectral {

struct QuadEmitter {
  Imath::V3f corner{0, 0, 0}, edge1{1, 0, 0}, edge2{0, 0, 1};

  Imath::V3f normal() const { return edge1.cross(edge2).normalized(); }
  float area() const { return edge1.cross(edge2).length(); }
  Imath::V3f center() const { return corner + 0.5f * (edge1 + edge2); }
  Imath::V3f point(float s, float t) const { return corner + s * edge1 + t * edge2; }
  // Whether any of the quad lies above the tangent plane of P (unit normal N).
  bool above(const Imath::V3f& P, const Imath::V3f& N) const {
    const Imath::V3f q[4] = {corner, corner + edge1, corner + edge1 + edge2, corner + edge2};
    for (const auto& v : q)
      if ((v - P).dot(N) > 0.0f) return true;
    return false;
  }
  // A point of the emitter's plane.
  const Imath::V3f& origin() const { return corner; }
};

struct DiscEmitter {
  Imath::V3f position{0, 0, 0};  // the centre
  Imath::V3f direction{0, 1, 0}; // the normal it emits towards (unit)
  float radius = 1.0f;

  Imath::V3f normal() const { return direction.normalized(); }
  float area() const { return std::numbers::pi_v<float> * radius * radius; }
  Imath::V3f center() const { return position; }
  Imath::V3f point(float s, float t) const {
    Imath::V3f t1, t2;
    orthonormalBasis(normal(), t1, t2);
    float x = 0.0f, y = 0.0f;
    concentricDisc(s, t, x, y);
    return position + radius * (x * t1 + y * t2);
  }
  bool above(const Imath::V3f& P, const Imath::V3f& N) const {
    const float cn = std::clamp(normal().dot(N), -1.0f, 1.0f);
    return (position - P).dot(N) + radius * std::sqrt(std::max(0.0f, 1.0f - cn * cn)) > 0.0f;
  }
  const Imath::V3f& origin() const { return position; }
};

struct AreaLight {
  static constexpr const char* kType = "area";
  static constexpr bool kExtended = true;  // samples jittered in their strata; shadow rays stop short of it
  std::variant<QuadEmitter, DiscEmitter> emitter;
  int samples = 16;
  bool twoSided = false;

  AreaLightGrid grid() const { return areaLightGrid(samples); }
  template <class F>
  decltype(auto) withEmitter(F&& f) const { return std::visit(std::forward<F>(f), emitter); }
  Imath::V3f normal() const { return withEmitter([](const auto& e) { return e.normal(); }); }
  float area() const { return withEmitter([](const auto& e) { return e.area(); }); }
  Imath::V3f center() const { return withEmitter([](const auto& e) { return e.center(); }); }
  // Point k of the grid, jittered by (u0, u1) ∈ [0, 1)² inside its stratum.
  Imath::V3f point(const AreaLightGrid& g, int k, float u0, float u1) const {
    float s = 0.0f, t = 0.0f;
    areaLightStratum(g, k, u0, u1, s, t);
    return withEmitter([&](const auto& e) { return e.point(s, t); });
  }

  int sampleCount() const { return grid().count(); }
  bool sample(const Imath::V3f& P, int k, float u0, float u1, LightSample& s) const {
    const AreaLightGrid g = grid();
    const Imath::V3f d = point(g, k, u0, u1) - P;
    const float r2 = d.length2();
    if (!(r2 > 0.0f) || !std::isfinite(r2)) return false;
    const float r = std::sqrt(r2);
    s.L = d / r;
    s.distance = r;
    float cosQ = -s.L.dot(normal());
    if (twoSided) cosQ = std::fabs(cosQ);
    s.factor = lambertianPatchFactor(cosQ, area() / static_cast<float>(g.count()), r2);
    return true;
  }
  // False when P lies behind a one-sided emitter's plane, or the whole emitter lies on or below
  // P's tangent plane (unit normal N on the side light may arrive from).
  bool canReach(const Imath::V3f& P, const Imath::V3f& N) const {
    return withEmitter([&](const auto& e) {
      if (!twoSided && !((P - e.origin()).dot(e.normal()) > 0.0f)) return false;
      return e.above(P, N);
    });
  }
  bool fadesWithDistance() const { return true; }

  static std::vector<std::string> keys();
  static AreaLight parse(const ObjectReader& r, PartContext& ctx, Spectrum& intensity);
  std::string describe() const;
};

}  // namespace spectral
