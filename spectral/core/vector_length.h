// Imath's Vec3<float>::length() and normalized(), to the bit, with their common case inline.
// Imath 3.1 takes a detour through lengthTiny() for |v|² < 2·FLT_MIN, and with it g++ 12 keeps
// length() out of line: perf showed a call on every normalisation of the renderer's hot path
// (camera ray, viewer direction, light direction). Here the detour is taken only for such tiny
// vectors, by calling Imath.
#pragma once
#include <Imath/ImathVec.h>

#include <cmath>
#include <limits>

namespace spectral {

// |v|, exactly as v.length().
inline float vectorLength(const Imath::V3f& v) {
  const float l2 = v.dot(v);
  if (l2 < 2.0f * std::numeric_limits<float>::min()) [[unlikely]]
    return v.length();
  return std::sqrt(l2);
}

// v/|v|, exactly as v.normalized(): the zero vector for v = 0.
inline Imath::V3f unitVector(const Imath::V3f& v) {
  const float l = vectorLength(v);
  if (l == 0.0f) [[unlikely]]
    return Imath::V3f(0.0f);
  return Imath::V3f(v.x / l, v.y / l, v.z / l);
}

// −d/|d|, the unit vector back along a ray (to the viewer). A direction that is unit to float
// rounding (|d|² within 1e-6 of 1; the camera's rays are normalised by PinholeCamera) is
// reversed as it is: normalising it again changes nothing but the last bit, yet its square
// root and divisions began every shading point's chain of dependent operations (bench_render:
// 83.3 → 80.7 ns a primary ray). Its length then differs from 1 by at most 5e-7.
inline Imath::V3f reversedUnit(const Imath::V3f& d) {
  const float l2 = d.dot(d);
  if (std::abs(l2 - 1.0f) <= 1e-6f) [[likely]]
    return -d;
  return unitVector(-d);
}

}  // namespace spectral
