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

// The position (s, t) ∈ [0, 1)² of stratum k (0 ≤ k < g.count()), jittered by (u0, u1) ∈ [0, 1)².
inline void areaLightStratum(const AreaLightGrid& g, int k, float u0, float u1, float& s, float& t) {
  s = (static_cast<float>(k % g.cols) + u0) / static_cast<float>(g.cols);
  t = (static_cast<float>(k / g.cols) + u1) / static_cast<float>(g.rows);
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

// The factor a patch ΔA of a Lambertian emitter brings to a point at squared distance r2 whose
// direction makes the angle θ_Q with the emitter's normal: cos θ_Q·ΔA/(π·r²), 0 behind it.
inline float lambertianPatchFactor(float cosThetaQ, float patchArea, float r2) {
  return cosThetaQ > 0.0f ? cosThetaQ * patchArea / (std::numbers::pi_v<float> * r2) : 0.0f;
}

}  // namespace spectral
