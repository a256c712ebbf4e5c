// Point-to-polygon form factor (spectral/models/README.md, "Radiosity form factor"): the fraction
// of the power leaving a differential Lambertian area at P (unit normal n) that reaches a planar
// polygon v_0 … v_{k−1} lying wholly on the front side of P's tangent plane, unoccluded:
//   F_dA→A = (1/2π) · Σ_i γ_i · n·(R_i × R_{i+1}) / |R_i × R_{i+1}|,   R_i = v_i − P,
// γ_i = ∠(R_i, R_{i+1}) — Lambert's formula (J. H. Lambert, Photometria, 1760), as written by
// Baum, Rushmeier & Winget, "Improving radiosity solutions through the use of analytically
// determined form-factors", SIGGRAPH 1989, eq. 6. The magnitude is taken, so either winding works.
// Accurate however near P the polygon is (no 1/r² sampling); a polygon crossing the tangent plane
// must be clipped to it first (spectral/radiosity/polygon_clip.h). γ from atan2(|a×b|, a·b) keeps
// its precision for nearly parallel edges.
#pragma once
#include <Imath/ImathVec.h>

#include <cmath>
#include <numbers>

namespace spectral {

inline double pointPolygonFormFactor(const Imath::V3d& P, const Imath::V3d& n, const Imath::V3d* v, int count) {
  double sum = 0.0;
  for (int i = 0; i < count; ++i) {
    const Imath::V3d a = v[i] - P, b = v[(i + 1) % count] - P;
    const Imath::V3d c = a.cross(b);
    const double len = c.length();
    if (!(len > 0.0)) continue;  // an edge through P or a zero edge adds nothing
    const double gamma = std::atan2(len, a.dot(b));
    sum += gamma * n.dot(c) / len;
  }
  return std::fabs(sum) / (2.0 * std::numbers::pi);
}

}  // namespace spectral
