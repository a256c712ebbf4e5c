// A direction of the cosine-weighted hemisphere around the unit normal n (pdf cos θ/π; Malley's
// method on Shirley & Chiu's concentric disc), for the path tracer and the radiosity gather.
#pragma once
#include <Imath/ImathVec.h>

#include <algorithm>
#include <cmath>

#include "../models/area_emitter.h"  // concentricDisc, orthonormalBasis

namespace spectral {

inline Imath::V3f cosineHemisphere(const Imath::V3f& n, float u0, float u1) {
  float x = 0.0f, y = 0.0f;
  concentricDisc(u0, u1, x, y);
  const float z = std::sqrt(std::max(0.0f, 1.0f - x * x - y * y));
  Imath::V3f t1, t2;
  orthonormalBasis(n, t1, t2);
  return (x * t1 + y * t2 + z * n).normalized();
}

}  // namespace spectral
