// Lambert plus f(r) on a plane, per pixel (spectral/models/README.md, "Diffuse reflection
// (Lambert)", "Distance attenuation"):
//   L(λ) = k_a(λ)·E_a(λ) + f(r)·k_d(λ)·cos θ·I_Lq(λ),  f(r) = 1/(c0·r² + c1·r + c2),
// evaluated here in double precision from the pixel's hit point, against the integrator's
// radiance for every pixel and every sampled wavelength. Spectral light and reflectance, so a
// mix-up of wavelengths would show.
#include <gtest/gtest.h>

#include <cmath>

#include "local_test_util.h"

using namespace spectral;
using namespace spectral::test;

namespace {

// Float geometry (hit point, r, cos θ) against double: a few ulp of the coordinates, relative.
constexpr double kRelTol = 2e-5;

Spectrum kdSpectrum() { return Spectrum::table({380, 500, 600, 780}, {0.2f, 0.7f, 0.4f, 0.9f}); }

}  // namespace

TEST(LambertPlane, PointLightWithAttenuationPerPixel) {
  Scene s = build::planeFromAbove(kdSpectrum(), 24, 20);
  s.materials[0].ka = Spectrum::constant(0.25f);
  const Light amb = build::ambientLight(Spectrum::blackbody(6500).scaled(1e-8f));
  const Vec3 lp{0.7f, 2.5f, -0.4f};
  const Light pt = build::pointLight(lp, Spectrum::blackbody(3000).scaled(2e-6f), {0.3f, 0.2f, 0.5f});
  s.lights = {amb, pt};
  const EmbreeScene geo(s);
  const LocalIntegrator<8> integ(s, geo);
  const auto w = SampledWavelengths<8>::sampleVisible(0.37f);
  int checked = 0;
  for (int y = 0; y < s.camera.height; ++y)
    for (int x = 0; x < s.camera.width; ++x) {
      Hit hit;
      const auto L = pixelRadiance(s, geo, integ, x, y, w, &hit);
      ASSERT_EQ(hit.shape, 0);
      const double dx = lp.x - hit.P.x, dy = lp.y - hit.P.y, dz = lp.z - hit.P.z;
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double cosTheta = dy / r;  // N = +y
      const double f = 1.0 / (0.3 * r * r + 0.2 * r + 0.5);
      for (int i = 0; i < 8; ++i) {
        const double l = w.lambda[i];
        const double expected = 0.25 * amb.intensity(static_cast<float>(l)) +
                                f * kdSpectrum()(static_cast<float>(l)) * cosTheta * pt.intensity(static_cast<float>(l));
        EXPECT_NEAR(L[i], expected, kRelTol * expected) << "pixel " << x << "," << y << " λ " << l;
      }
      ++checked;
    }
  EXPECT_EQ(checked, 24 * 20);
}

TEST(LambertPlane, DirectionalLightIsUnattenuatedPerPixel) {
  Scene s = build::planeFromAbove(kdSpectrum(), 20, 20);
  // f(∞) = 1: a directional light has no attenuation.
  const Vec3 dir = Imath::V3f(0.3f, -1.0f, 0.2f).normalized();
  const Light d = build::directionalLight(dir, Spectrum::blackbody(5000).scaled(1e-6f));
  s.lights = {d};
  const EmbreeScene geo(s);
  const LocalIntegrator<16> integ(s, geo);
  const auto w = SampledWavelengths<16>::sampleUniform(0.11f);
  const double cosTheta = -static_cast<double>(dir.y);  // the same everywhere
  for (int y = 0; y < s.camera.height; ++y)
    for (int x = 0; x < s.camera.width; ++x) {
      const auto L = pixelRadiance(s, geo, integ, x, y, w);
      for (int i = 0; i < 16; ++i) {
        const double expected = kdSpectrum()(w.lambda[i]) * cosTheta * d.intensity(w.lambda[i]);
        EXPECT_NEAR(L[i], expected, kRelTol * expected) << "pixel " << x << "," << y;
      }
    }
}
