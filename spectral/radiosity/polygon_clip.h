// Sutherland–Hodgman clipping of a convex polygon to a half-space, for the point-to-polygon form
// factor (the part of a source in front of the receiving point's tangent plane).
#pragma once
#include <Imath/ImathVec.h>

namespace spectral::radiosity {

// Keeps the part of p[0 … count−1] where n·(x − P) ≥ 0 into out (room for count + 1 vertices);
// returns its vertex count (0: nothing left).
inline int clipToHalfSpace(const Imath::V3d* p, int count, const Imath::V3d& P, const Imath::V3d& n, Imath::V3d* out) {
  int k = 0;
  for (int i = 0; i < count; ++i) {
    const Imath::V3d& a = p[i];
    const Imath::V3d& b = p[(i + 1) % count];
    const double da = n.dot(a - P), db = n.dot(b - P);
    if (da >= 0.0) out[k++] = a;
    if ((da >= 0.0) != (db >= 0.0)) out[k++] = a + (da / (da - db)) * (b - a);
  }
  return k;
}

}  // namespace spectral::radiosity
