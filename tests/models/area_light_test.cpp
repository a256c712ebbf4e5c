// Area lights against closed forms of the irradiance on a parallel plane. A Lambertian emitter of
// exitance M (radiance M/π) gives, at a point P facing it (Modest, Radiative Heat Transfer, 3rd
// ed., appendix D, view factors from a differential element to a parallel disc / rectangle):
//   disc of radius R on the axis at height h:  E = M·R²/(R² + h²);
//   rectangle a × b, P under one corner at distance h, with A = a/h, B = b/h:
//     E = M/(2π)·[A/√(1+A²)·atan(B/√(1+A²)) + B/√(1+B²)·atan(A/√(1+B²))],
//   and under the centre of an a × b rectangle: four such corners of a/2 × b/2.
// With k_d = 1 and the lecture's Lambert (no 1/π), the rendered radiance equals E.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "local_test_util_models.h"

using namespace spectral;

namespace {

double cornerE(double M, double a, double b, double h) {
  const double A = a / h, B = b / h;
  return M / (2 * std::numbers::pi) *
         (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) + B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B)));
}

}  // namespace

TEST(AreaLight, DiscOnAxisIrradiance) {
  for (double h : {0.5, 1.0, 3.0}) {
    Scene s = build::planeFromAbove(Spectrum::constant(1.0f));
    s.lights = {build::discAreaLight({0, static_cast<float>(h), 0}, {0, -1, 0}, 0.8f, Spectrum::constant(5.0f), 1024)};
    const double E = 5.0 * 0.64 / (0.64 + h * h);
    const double got = test::meanRadianceAt(s, {0, 0, 0}, 8);
    // Stratified 32 × 32 samples, mean of 8 jitters: the smooth integrand leaves ~1e-4.
    EXPECT_NEAR(got, E, 2e-3 * E) << "h = " << h;
  }
}

TEST(AreaLight, QuadUnderItsCentreAndUnderACorner) {
  Scene s = build::planeFromAbove(Spectrum::constant(1.0f));
  const double a = 2.0, b = 1.2, h = 0.9;
  // Seen from below it must face down: edge1 × edge2 = −y.
  s.lights = {build::quadAreaLight({-1.0f, static_cast<float>(h), -0.6f}, {static_cast<float>(a), 0, 0},
                                   {0, 0, static_cast<float>(b)}, Spectrum::constant(3.0f), 900)};
  AreaLight& area = *s.lights[0].as<AreaLight>();
  QuadEmitter& quad = std::get<QuadEmitter>(area.emitter);
  const double centre = 4 * cornerE(3.0, a / 2, b / 2, h);
  EXPECT_NEAR(test::meanRadianceAt(s, {0, 0, 0}, 8), centre, 2e-3 * centre);
  const double corner = cornerE(3.0, a, b, h);
  EXPECT_NEAR(test::meanRadianceAt(s, {-1.0f, 0, -0.6f}, 8), corner, 3e-3 * corner);
  // One-sided: turned away (edge1 × edge2 = +y) the plane below gets nothing, and no shadow ray.
  std::swap(quad.edge1, quad.edge2);
  RayCounters rc;
  EXPECT_EQ(test::meanRadianceAt(s, {0, 0, 0}, 1, &rc), 0.0);
  EXPECT_EQ(rc.shadow, 0u);
  EXPECT_GT(rc.shadowSkipped, 0u);
  area.twoSided = true;
  EXPECT_NEAR(test::meanRadianceAt(s, {0, 0, 0}, 8), centre, 2e-3 * centre);
}

TEST(AreaLight, SoftShadowIsPartial) {
  // A small occluder between a disc light and the plane: the point under it sees part of the
  // light (penumbra): strictly between 0 and the unoccluded irradiance.
  Scene s = build::planeFromAbove(Spectrum::constant(1.0f));
  s.lights = {build::discAreaLight({0, 2, 0}, {0, -1, 0}, 1.0f, Spectrum::constant(1.0f), 256)};
  s.shapes.push_back(build::sphere({0, 1, 0}, 0.25f, 0));
  const double open = 1.0 / (1.0 + 4.0);
  const double got = test::meanRadianceAt(s, {0, 0, 0}, 4);
  EXPECT_GT(got, 0.2 * open);
  EXPECT_LT(got, 0.9 * open);
}
