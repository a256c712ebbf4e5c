// Goniometric light (spectral/models/README.md, "Goniometric light"): a point light whose intensity depends on
// the direction, I_Lq(λ, γ, C) = T(γ, C)·I_Lq(λ), T a type C table (IES LM-63 data or an inline
// table, spectral/core/goniometric_table.h): γ the angle from the light's axis, C the angle
// around it from the reference half-plane. T is interpolated bilinearly in (γ, C); directions
// outside the table's vertical range get 0.
#pragma once
#include <Imath/ImathVec.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "../core/goniometric_table.h"

namespace spectral {

namespace detail {
// Index i and weight t with a[i] ≤ x ≤ a[i+1], x = (1−t)·a[i] + t·a[i+1]; a.size() ≥ 2 and
// a[0] ≤ x ≤ a.back().
inline void bracket(const std::vector<float>& a, float x, size_t& i, float& t) {
  const auto it = std::upper_bound(a.begin(), a.end(), x);
  i = it == a.begin() ? 0 : static_cast<size_t>(it - a.begin()) - 1;
  if (i >= a.size() - 1) i = a.size() - 2;
  const float d = a[i + 1] - a[i];
  t = d > 0.0f ? std::clamp((x - a[i]) / d, 0.0f, 1.0f) : 0.0f;
}
}  // namespace detail

// T(γ, C), γ in [0°, 180°], C in degrees (any value: taken modulo 360°).
inline float goniometricValue(const GoniometricTable& t, float gammaDeg, float cDeg) {
  if (!(gammaDeg >= t.vertical.front() && gammaDeg <= t.vertical.back())) return 0.0f;
  size_t iv = 0;
  float tv = 0.0f;
  detail::bracket(t.vertical, gammaDeg, iv, tv);
  auto column = [&](size_t h) { return (1.0f - tv) * t.at(h, iv) + tv * t.at(h, iv + 1); };
  if (t.horizontal.size() == 1) return column(0);
  float c = std::fmod(cDeg, 360.0f);
  if (c < 0.0f) c += 360.0f;
  if (!(c >= 0.0f && c <= 360.0f)) c = 0.0f;  // NaN
  size_t ih = 0;
  float th = 0.0f;
  detail::bracket(t.horizontal, c, ih, th);
  return (1.0f - th) * column(ih) + th * column(ih + 1);
}

// The table's angles of the direction d (unit, from the light outwards) in the frame of axis
// (γ = 0°, unit) and reference (C = 0°, unit, perpendicular to axis); C = 90° along axis × reference.
inline void goniometricAngles(const Imath::V3f& d, const Imath::V3f& axis, const Imath::V3f& reference, float& gammaDeg,
                              float& cDeg) {
  constexpr float kDeg = 180.0f / std::numbers::pi_v<float>;
  const float cg = std::clamp(d.dot(axis), -1.0f, 1.0f);
  gammaDeg = std::acos(cg) * kDeg;
  const Imath::V3f y = axis.cross(reference);
  const float x = d.dot(reference), yy = d.dot(y);
  cDeg = (x == 0.0f && yy == 0.0f) ? 0.0f : std::atan2(yy, x) * kDeg;
  if (cDeg < 0.0f) cDeg += 360.0f;
}

}  // namespace spectral
