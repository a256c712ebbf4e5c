// Element-to-element form factors of the radiosity solver. F from receiver element j (side t) to
// source element i (side s):
//   F_ji = (1/A_j) ∫_{A_j} F_dA(x)→A_i(clipped) · V(x, A_i) dA(x)
// with F_dA→A the analytic point-to-polygon form factor (spectral/models/polygon_form_factor.h) of
// the source clipped to x's front half-space (polygon_clip.h), integrated over the receiver by
// collapsed Gauss–Legendre quadrature of `order`² points (the square's Gauss rule mapped onto
// the triangle by the Duffy collapse), times the fraction V of `visibilityRays` rays from x to
// fixed points of the source that no occluder blocks (Embree; none: V = 1). x must lie on side s
// of the source's plane, else F = 0. The analytic kernel is exact however close the source is, so
// touching and near elements need only the quadrature of a smooth (or, at a shared edge, d·log d)
// integrand; `order` is chosen from the elements' size over their distance (quadratureOrder).
#pragma once
#include <Imath/ImathVec.h>

#include <vector>

#include "elements.h"

namespace spectral::radiosity {

class Visibility;

// Points and weights (Σ w = 1) of the collapsed Gauss–Legendre rule of order n on a triangle, as
// barycentric (u, v) of b and c: x = a + u·(b − a) + v·(c − a).
struct TrianglePoint {
  double u = 0, v = 0, w = 0;
};
const std::vector<TrianglePoint>& triangleRule(int order);

// Unoccluded form factor from the triangle r (normal nr, front side) to the convex polygon p, averaged over the triangle with triangleRule(order).
double triangleToPolygonFormFactor(const Imath::V3d r[3], const Imath::V3d& nr, const Imath::V3d* p, int count, int order);

struct FormFactorOptions {
  int maxOrder = 6;        // quadrature order cap (order² points), used for neighbours
  int visibilityRays = 4;  // rays per receiver point (1: to the source's centroid)
  int nearSubdivision = 4; // touching neighbours: the receiver cut into this² sub-triangles
  // Skip the per-point rays of a pair whose 16 probe segments (corners and centroids) are all
  // unblocked (form_factor.cpp): an occluder that none of them meets is missed.
  bool visibilityProbe = true;
};

// Whether the two are neighbours (their sizes at least 1.2 × their centroids' distance): the
// quadrature of touching elements.
bool nearFactor(const Element& receiver, const Element& source);

// From the sizes over the distance r = (d_i + d_j)/|c_i − c_j|: 1 (r < 0.25), 2 (< 0.6), 3 (< 1.2),
// maxOrder for neighbours (then with nearSubdivision² sub-triangles).
int quadratureOrder(const Element& receiver, const Element& source, int maxOrder);

// Receiver j (side t) and source i (side s) in double precision, and whether they can exchange
// light at all: some corner of each in front of the other's side by more than eps = 1e-5 of their
// sizes (coplanar elements see nothing of each other; Lambert's sum would give the winding
// number of a degenerate sliver there). elementFormFactor's quick rejection, and the
// hierarchical solver's oracle's.
struct FacingPair {
  Imath::V3d rec[3], src[3];  // corners
  Imath::V3d nr, ns;          // the sides' normals
  double eps = 0.0;
};
bool facingPair(const ElementMesh& mesh, size_t j, int t, size_t i, int s, FacingPair& out);

// F from element j, side t to element i, side s (0 front, 1 back), as above.
double elementFormFactor(const ElementMesh& mesh, size_t j, int t, size_t i, int s, const Visibility* vis,
                         const FormFactorOptions& opt);

}  // namespace spectral::radiosity
