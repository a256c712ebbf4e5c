// A Lambert sphere under one point light, rendered, against the closed form per pixel:
//   L(λ) = k_d(λ)·cos θ·I(λ)·f(r),  f(r) = 1/(c0·r² + c1·r + c2),
// converted to XYZ over exactly the wavelengths the render used.
//
// How wavelength and pixel noise are removed: the render uses the deterministic "even" mode and
// samples every pixel at its centre. Sample s of S carries wavelengths
//   λ_{s,i} = 360 nm + ((s + ½)/(S·N) + i/N)·470 nm,  pdf 1/470 nm,
// the midpoint grid of N·S points; the reference sums the closed form over the same grid with the
// same weights (XYZ = (1/(N·S)) Σ L(λ)·cmf(λ)·470 nm / ∫ȳ). What remains between the two is the
// renderer's float arithmetic, so 1e-3 relative is a wide margin.
//
// Independent parts: the reference finds the hit by its own double-precision ray–sphere
// solution from the camera's definition (not through Embree or PinholeCamera), accumulates in
// double and takes the CIE tables through colorimetry.h's cmf() (the film uses its own 1 nm
// look-up table).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "spectral/color/colorimetry.h"
#include "spectral/render/renderer.h"
#include "tests/support/scene_builder.h"

using namespace spectral;

namespace {

struct V {
  double x, y, z;
  V operator+(V o) const { return {x + o.x, y + o.y, z + o.z}; }
  V operator-(V o) const { return {x - o.x, y - o.y, z - o.z}; }
  V operator*(double s) const { return {x * s, y * s, z * s}; }
  double dot(V o) const { return x * o.x + y * o.y + z * o.z; }
  double len() const { return std::sqrt(dot(*this)); }
};

constexpr int kW = 96, kH = 72;
const V kCam{0.3, 0.2, -4.0};
const V kLight{2.0, 2.5, -3.0};
constexpr double kFov = 40.0;
const std::array<float, 3> kAtt{0.05f, 0.1f, 0.5f};

Scene makeScene() {
  Scene s;
  s.path = "diffuse-sphere";
  s.camera = build::camera({0.3f, 0.2f, -4.0f}, {0.3f, 0.2f, 0.0f}, kW, kH, static_cast<float>(kFov));
  s.materials = {build::lambert(Spectrum::table({360, 450, 520, 610, 830}, {0.15f, 0.8f, 0.35f, 0.6f, 0.4f}), "diffuse")};
  s.lights = {build::pointLight({2.0f, 2.5f, -3.0f}, Spectrum::blackbody(3200).scaled(1.0f / 700.0f), kAtt)};
  s.shapes = {build::sphere({0, 0, 0}, 1, 0)};
  return s;
}

// Camera from its definition: forward +z, right +x, up +y (position to look_at is along +z).
V primary(double px, double py) {
  const double t = std::tan(kFov / 2 * std::numbers::pi / 180);
  const double sx = (2 * px / kW - 1) * t * kW / kH, sy = (1 - 2 * py / kH) * t;
  const V d{sx, sy, 1.0};
  return d * (1.0 / d.len());
}
// Unit sphere at the origin: the nearest root of |o + t·d|² = 1.
std::optional<V> hitSphere(V d) {
  const double b = kCam.dot(d), c = kCam.dot(kCam) - 1.0;
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  return kCam + d * (-b - std::sqrt(disc));
}
// cos θ at the hit through film point (px, py), or nullopt for a miss.
std::optional<double> cosTheta(double px, double py) {
  const auto P = hitSphere(primary(px, py));
  if (!P) return std::nullopt;
  const V L = kLight - *P;
  return P->dot(L) / L.len();  // N = P on the unit sphere
}

}  // namespace

class DiffuseSphere : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(DiffuseSphere, MatchesClosedFormPerPixel) {
  const auto [N, spp] = GetParam();
  const Scene scene = makeScene();
  RenderOptions opt;
  opt.wavelengths = N;
  opt.spp = spp;
  opt.sampling = WavelengthSampling::Even;
  opt.pixelSampling = PixelSampling::Center;
  opt.progress = false;
  Renderer r(scene, opt);
  const Film film = r.render();

  const Spectrum& kd = scene.materials[0].kd;
  const Spectrum& I = scene.lights[0].intensity;
  const double yInt = cmfYIntegral(Observer::CIE1931_2deg);
  int compared = 0, dark = 0;
  double worst = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      // The footprint: centre and corners. Skip it if it touches the silhouette or the terminator.
      const auto c = cosTheta(x + 0.5, y + 0.5);
      bool allHit = c.has_value(), anyHit = c.has_value(), allLit = c && *c > 0, anyLit = c && *c > 0;
      for (double cx : {0.0, 1.0})
        for (double cy : {0.0, 1.0}) {
          const auto k = cosTheta(x + cx, y + cy);
          allHit = allHit && k;
          anyHit = anyHit || k;
          allLit = allLit && k && *k > 0;
          anyLit = anyLit || (k && *k > 0);
        }
      const Imath::V3d got = film.pixelXyz(x, y);
      if (!anyHit || (allHit && !anyLit)) {  // background, or the unlit side: exactly black
        EXPECT_EQ(got, Imath::V3d(0.0)) << x << "," << y;
        ++dark;
        continue;
      }
      if (!allHit || !allLit) continue;

      const V P = *hitSphere(primary(x + 0.5, y + 0.5));
      const double r2 = (kLight - P).dot(kLight - P), rr = std::sqrt(r2);
      const double f = 1.0 / (kAtt[0] * r2 + kAtt[1] * rr + kAtt[2]);
      Imath::V3d ref(0.0);
      for (int s = 0; s < spp; ++s)
        for (int i = 0; i < N; ++i) {
          const double u = (s + 0.5) / (static_cast<double>(spp) * N) + static_cast<double>(i) / N;
          const double lambda = 360.0 + u * 470.0;
          const double L = kd(static_cast<float>(lambda)) * *c * I(static_cast<float>(lambda)) * f;
          for (int a = 0; a < 3; ++a)
            ref[a] += L * cmf(Observer::CIE1931_2deg, a)(static_cast<float>(lambda)) * 470.0 / yInt;
        }
      ref /= static_cast<double>(N) * spp;
      for (int a = 0; a < 3; ++a) {
        const double rel = std::fabs(got[a] - ref[a]) / ref[a];
        worst = std::max(worst, rel);
        EXPECT_LE(rel, 1e-3) << "pixel " << x << "," << y << " axis " << a << ": " << got[a] << " vs " << ref[a];
      }
      ++compared;
    }
  // The test must have looked at most of the lit disc (about a quarter of the image here).
  EXPECT_GT(compared, kW * kH / 8);
  EXPECT_GT(dark, kW * kH / 4);
  RecordProperty("worst_relative_error", std::to_string(worst));
  std::printf("N=%d spp=%d: %d pixels compared, worst relative error %.3g\n", N, spp, compared, worst);
}

INSTANTIATE_TEST_SUITE_P(WavelengthCounts, DiffuseSphere,
                         ::testing::Values(std::pair{16, 1}, std::pair{8, 2}, std::pair{4, 3}));
