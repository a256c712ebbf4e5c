// Form factors against closed forms (issue 11): the analytic point-to-polygon kernel
// (spectral/models/polygon_form_factor.h) integrated over the receiver (form_factor.h).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "spectral/models/polygon_form_factor.h"
#include "spectral/radiosity/elements.h"
#include "spectral/radiosity/form_factor.h"
#include "spectral/radiosity/visibility.h"
#include "tests/support/scene_builder.h"

namespace spectral::radiosity {
namespace {

using V3d = Imath::V3d;

// F from a receiver polygon (convex, fanned into triangles, each cut into m² by its edges'
// midpoint lattice) to a source polygon: Σ A_k F_k / A over the receiver's small triangles.
double polygonToPolygon(const std::vector<V3d>& rec, const std::vector<V3d>& src, int m, int order) {
  const V3d n = ((rec[1] - rec[0]).cross(rec[2] - rec[0])).normalized();
  double sum = 0.0, area = 0.0;
  for (size_t f = 1; f + 1 < rec.size(); ++f) {
    const V3d a = rec[0], b = rec[f], c = rec[f + 1];
    auto P = [&](int i, int j) { return a + (static_cast<double>(i) / m) * (b - a) + (static_cast<double>(j) / m) * (c - a); };
    for (int j = 0; j < m; ++j)
      for (int i = 0; i + j < m; ++i) {
        V3d t1[3] = {P(i, j), P(i + 1, j), P(i, j + 1)};
        double A = 0.5 * ((t1[1] - t1[0]).cross(t1[2] - t1[0])).length();
        sum += A * triangleToPolygonFormFactor(t1, n, src.data(), static_cast<int>(src.size()), order);
        area += A;
        if (i + j < m - 1) {
          V3d t2[3] = {P(i + 1, j), P(i + 1, j + 1), P(i, j + 1)};
          A = 0.5 * ((t2[1] - t2[0]).cross(t2[2] - t2[0])).length();
          sum += A * triangleToPolygonFormFactor(t2, n, src.data(), static_cast<int>(src.size()), order);
          area += A;
        }
      }
  }
  return sum / area;
}

// A regular k-gon of the disc's area (radius r·√(2π / (k·sin(2π/k)))), centre c, in the plane z = c.z.
std::vector<V3d> disc(double r, double z, int k, bool up) {
  const double R = r * std::sqrt(2.0 * std::numbers::pi / (k * std::sin(2.0 * std::numbers::pi / k)));
  std::vector<V3d> p;
  for (int i = 0; i < k; ++i) {
    const double phi = 2.0 * std::numbers::pi * (up ? i : -i) / k;
    p.push_back({R * std::cos(phi), R * std::sin(phi), z});
  }
  return p;
}

double discsClosedForm(double r1, double r2, double h) {  // coaxial parallel discs, Howell's catalogue C-41
  const double R1 = r1 / h, R2 = r2 / h, X = 1.0 + (1.0 + R2 * R2) / (R1 * R1);
  return 0.5 * (X - std::sqrt(X * X - 4.0 * (R2 / R1) * (R2 / R1)));
}

// Howell's catalogue (A Catalog of Radiation Heat Transfer Configuration Factors), C-14: two
// perpendicular rectangles h × l and w × l sharing the edge l; H = h/l, W = w/l.
double perpendicularClosedForm(double H, double W) {
  const double H2 = H * H, W2 = W * W, S = std::sqrt(H2 + W2);
  const double a = (1 + W2) * (1 + H2) / (1 + W2 + H2);
  const double b = std::pow(W2 * (1 + W2 + H2) / ((1 + W2) * (W2 + H2)), W2);
  const double c = std::pow(H2 * (1 + H2 + W2) / ((1 + H2) * (H2 + W2)), H2);
  return (W * std::atan(1 / W) + H * std::atan(1 / H) - S * std::atan(1 / S) + 0.25 * std::log(a * b * c)) /
         (std::numbers::pi * W);
}
// C-11: parallel, directly opposed rectangles a × b at distance c; X = a/c, Y = b/c.
double parallelClosedForm(double X, double Y) {
  const double x1 = std::sqrt(1 + X * X), y1 = std::sqrt(1 + Y * Y);
  return 2.0 / (std::numbers::pi * X * Y) *
         (std::log(x1 * y1 / std::sqrt(1 + X * X + Y * Y)) + X * y1 * std::atan(X / y1) + Y * x1 * std::atan(Y / x1) -
          X * std::atan(X) - Y * std::atan(Y));
}

TEST(RadiosityFormFactor, PointToPolygonMatchesTheDiscClosedForm) {
  // A point under the centre of a disc of radius a at height h: F = a²/(a² + h²). The 4096-gon of
  // equal area stands in for the disc; its error is O(k⁻²) of the rim's shape, below 1e-6 here.
  const std::vector<V3d> d = disc(1.0, 1.0, 4096, true);
  const double f = pointPolygonFormFactor(V3d(0, 0, 0), V3d(0, 0, 1), d.data(), static_cast<int>(d.size()));
  EXPECT_NEAR(f, 0.5, 1e-6);
}

TEST(RadiosityFormFactor, CoaxialDiscsRadiusEqualsDistance) {
  const double exact = discsClosedForm(1.0, 1.0, 1.0);
  EXPECT_NEAR(exact, 0.381966, 1e-6);
  // Discs as regular 256-gons of the disc's area. The polygon error, measured by the same
  // integration with 512-gons: |F_256 − F_512| below 2e-6 (printed), far inside the 1e-4 asked.
  const double f256 = polygonToPolygon(disc(1.0, 0.0, 256, true), disc(1.0, 1.0, 256, false), 1, 6);
  const double f512 = polygonToPolygon(disc(1.0, 0.0, 512, true), disc(1.0, 1.0, 512, false), 1, 6);
  RecordProperty("F_256", std::to_string(f256));
  std::printf("discs: F_256 = %.7f, F_512 = %.7f, exact %.7f\n", f256, f512, exact);
  EXPECT_NEAR(f256, f512, 2e-6);
  EXPECT_NEAR(f256, exact, 2e-6);
}

TEST(RadiosityFormFactor, PerpendicularSquaresSharingAnEdge) {
  // Unit squares in z = 0 and x = 0 sharing the edge on the y axis: F = 0.200044 (Howell C-14).
  const std::vector<V3d> floor = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const std::vector<V3d> wall = {{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}};
  const double exact = perpendicularClosedForm(1.0, 1.0);
  EXPECT_NEAR(exact, 0.200044, 1e-6);
  // The integrand has a d·log d term at the shared edge: the receiver cut 16² × 2 triangles with
  // 6² Gauss points each meets the closed form to 1e-6 (m = 4: 4e-7 away already).
  EXPECT_NEAR(polygonToPolygon(floor, wall, 16, 6), exact, 1e-6);
  EXPECT_NEAR(polygonToPolygon(floor, wall, 4, 6), exact, 1e-6);
}

TEST(RadiosityFormFactor, OppositeFacesOfAUnitCube) {
  const std::vector<V3d> bottom = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const std::vector<V3d> top = {{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}};
  const double exact = parallelClosedForm(1.0, 1.0);
  EXPECT_NEAR(exact, 0.199825, 1e-6);
  EXPECT_NEAR(polygonToPolygon(bottom, top, 2, 6), exact, 1e-7);
}

// A closed unit cube of six quads facing inwards (the solver's own elements, h = 0.25: 32
// triangles per face), white, no emission.
Scene closedCube(float h = 0.25f) {
  Scene s;
  s.path = "cube";
  const int white = build::addMaterial(s, build::lambert(Spectrum::constant(0.5f), "white"));
  using V = Vec3;
  s.shapes.push_back(build::quad(V(0, 0, 0), V(0, 0, 1), V(1, 0, 0), white, "bottom"));  // normal +y
  s.shapes.push_back(build::quad(V(0, 1, 0), V(1, 0, 0), V(0, 0, 1), white, "top"));     // −y
  s.shapes.push_back(build::quad(V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), white, "back"));    // +z
  s.shapes.push_back(build::quad(V(0, 0, 1), V(0, 1, 0), V(1, 0, 0), white, "front"));   // −z
  s.shapes.push_back(build::quad(V(0, 0, 0), V(0, 1, 0), V(0, 0, 1), white, "left"));    // +x
  s.shapes.push_back(build::quad(V(1, 0, 0), V(0, 0, 1), V(0, 1, 0), white, "right"));   // −x
  s.render.radiosity.maxEdge = h;
  return s;
}

TEST(RadiosityFormFactor, ClosedCubeRowsSumToOneAndReciprocityHolds) {
  const Scene scene = closedCube();
  const ElementMesh mesh = buildElements(scene, scene.render.radiosity);
  ASSERT_EQ(mesh.elements.size(), 6u * 32u);
  const Visibility vis(mesh);
  FormFactorOptions fo;
  double worstSum = 0.0, worstRecip = 0.0;
  const size_t n = mesh.elements.size();
  for (size_t i = 0; i < n; i += 7) {  // every 7th element as the source
    // Σ_j F_ij = Σ_j A_j F_ji / A_i, the front (inner) sides.
    double sum = 0.0;
    for (size_t j = 0; j < n; ++j) sum += mesh.elements[j].area * elementFormFactor(mesh, j, 0, i, 0, &vis, fo);
    sum /= mesh.elements[i].area;
    worstSum = std::max(worstSum, std::fabs(sum - 1.0));
    // Nothing reaches the outer (back) sides.
    for (size_t j = 0; j < n; j += 13) EXPECT_EQ(elementFormFactor(mesh, j, 1, i, 0, &vis, fo), 0.0);
    for (size_t j = 0; j < n; j += 5) {
      const double aij = mesh.elements[i].area * elementFormFactor(mesh, i, 0, j, 0, &vis, fo);
      const double aji = mesh.elements[j].area * elementFormFactor(mesh, j, 0, i, 0, &vis, fo);
      worstRecip = std::max(worstRecip, std::fabs(aij - aji) / (mesh.elements[i].area));
    }
  }
  std::printf("cube: worst |row sum − 1| = %.3g, worst |A_i F_ij − A_j F_ji| / A_i = %.3g\n", worstSum, worstRecip);
  // Measured with the defaults (order 6, neighbours cut 4²): 2.9e-5 and 6.5e-5; the issue asks 1e-4.
  EXPECT_LT(worstSum, 1e-4);
  EXPECT_LT(worstRecip, 1e-4);
}

}  // namespace
}  // namespace spectral::radiosity
