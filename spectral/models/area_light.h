// Area lights (spectral/models/README.md, "Area lights": an emitting surface of exitance M(λ),
// integrated over the surface), for soft shadows. The emitter is Lambertian: radiance
// L_e(λ) = M(λ)/π in every direction of its front side. A patch ΔA of it around Q, seen from P
// at distance r, gives the point-light incidence
//   I_Lq(λ)·f(r) = L_e(λ)·cos θ_Q·ΔA / r² = M(λ)·cos θ_Q·ΔA / (π·r²),
// θ_Q the angle between the emitter's normal and the direction Q → P; summed over the patches
// this is the irradiance integral ∫ L_e·cos θ_Q·cos θ_P / r² dA once the local model multiplies
// by cos θ_P (Lambert). The inverse-square law is part of the integral: area lights have no
// f(r) of their own.
//
// Sampling: `samples` is rounded up to a full cols × rows grid (cols = ⌈√samples⌉,
// rows = ⌈samples/cols⌉) of equal-area strata, one jittered point in each; on a disc the grid is
// carried over by Shirley & Chiu's concentric map ("A Low Distortion Map Between Disk and
// Square", 1997), which keeps strata of equal area.
#pragma once
#include <Imath/ImathVec.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "../scene/scene.h"

namespace spectral {

struct AreaLightGrid {
  int cols = 1, rows = 1;
  int count() const { return cols * rows; }
};
inline AreaLightGrid areaLightGrid(int samples) {
  samples = std::max(samples, 1);
  AreaLightGrid g;
  g.cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(samples))));
  g.rows = (samples + g.cols - 1) / g.cols;
  return g;
}

inline Imath::V3f areaLightNormal(const Light& l) {
  if (l.areaShape == AreaLightShape::Quad) return l.edge1.cross(l.edge2).normalized();
  return l.direction.normalized();
}
inline float areaLightArea(const Light& l) {
  if (l.areaShape == AreaLightShape::Quad) return l.edge1.cross(l.edge2).length();
  return std::numbers::pi_v<float> * l.radius * l.radius;
}

// Two unit vectors spanning the plane perpendicular to the unit vector n.
inline void orthonormalBasis(const Imath::V3f& n, Imath::V3f& t1, Imath::V3f& t2) {
  const Imath::V3f a = std::fabs(n.x) < 0.9f ? Imath::V3f(1, 0, 0) : Imath::V3f(0, 1, 0);
  t1 = a.cross(n).normalized();
  t2 = n.cross(t1);
}

// Shirley & Chiu's concentric map of (s, t) ∈ [0, 1]² to the unit disc.
inline void concentricDisc(float s, float t, float& x, float& y) {
  const float a = 2.0f * s - 1.0f, b = 2.0f * t - 1.0f;
  if (a == 0.0f && b == 0.0f) {
    x = y = 0.0f;
    return;
  }
  constexpr float q = std::numbers::pi_v<float> / 4.0f;
  float r, phi;
  if (std::fabs(a) > std::fabs(b)) {
    r = a;
    phi = q * (b / a);
  } else {
    r = b;
    phi = 2.0f * q - q * (a / b);
  }
  x = r * std::cos(phi);
  y = r * std::sin(phi);
}

// Point k of the grid (0 ≤ k < grid.count()), jittered by (u0, u1) ∈ [0, 1)² inside its stratum.
inline Imath::V3f areaLightPoint(const Light& l, const AreaLightGrid& g, int k, float u0, float u1) {
  const float s = (static_cast<float>(k % g.cols) + u0) / static_cast<float>(g.cols);
  const float t = (static_cast<float>(k / g.cols) + u1) / static_cast<float>(g.rows);
  if (l.areaShape == AreaLightShape::Quad) return l.corner + s * l.edge1 + t * l.edge2;
  Imath::V3f t1, t2;
  orthonormalBasis(areaLightNormal(l), t1, t2);
  float x = 0.0f, y = 0.0f;
  concentricDisc(s, t, x, y);
  return l.position + l.radius * (x * t1 + y * t2);
}

// Whether any of the light can reach a point P whose surface has the unit normal N (on the side
// light may arrive from): false when P lies behind a one-sided emitter's plane, or the whole
// emitter lies on or below P's tangent plane.
inline bool areaLightCanReach(const Light& l, const Imath::V3f& P, const Imath::V3f& N) {
  const Imath::V3f n = areaLightNormal(l);
  const Imath::V3f c = l.areaShape == AreaLightShape::Quad ? l.corner : l.position;
  if (!l.twoSided && !((P - c).dot(n) > 0.0f)) return false;
  if (l.areaShape == AreaLightShape::Quad) {
    const Imath::V3f q[4] = {l.corner, l.corner + l.edge1, l.corner + l.edge1 + l.edge2, l.corner + l.edge2};
    for (const auto& v : q)
      if ((v - P).dot(N) > 0.0f) return true;
    return false;
  }
  const float cn = std::clamp(n.dot(N), -1.0f, 1.0f);
  return (l.position - P).dot(N) + l.radius * std::sqrt(std::max(0.0f, 1.0f - cn * cn)) > 0.0f;
}

}  // namespace spectral
