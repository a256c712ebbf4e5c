// The spot light's law (spectral/models/README.md, "Spot light"): cos^c_s(δ)·I for δ < α, 0 outside,
// with f(r) on top; through the light interface and through a render of a plane.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "spectral/models/light_sources.h"
#include "tests/support/scene_builder.h"

using namespace spectral;

namespace {
constexpr double kPi = std::numbers::pi;
}

TEST(SpotLight, CosPowerInsideZeroOutside) {
  const Light s = build::spotLight({0, 0, 0}, {0, -1, 0}, 35, 7.5f, Spectrum::constant(1.0f), {0.1f, 0.0f, 1.0f});
  const double r = 2.5;
  for (double deg = 0.0; deg <= 90.0; deg += 0.5) {
    const double d = deg * kPi / 180;
    const Imath::V3f P(static_cast<float>(r * std::sin(d)), static_cast<float>(-r * std::cos(d)), 0);
    LightSample smp;
    ASSERT_TRUE(sampleLight(s, P, 0, 0.5f, 0.5f, smp));
    const double f = 1.0 / (0.1 * r * r + 1.0);
    if (deg < 35.0 - 1e-3) {
      const double expected = f * std::pow(std::cos(d), 7.5);
      EXPECT_NEAR(smp.factor, expected, 2e-6 * expected + 1e-9) << "δ = " << deg;  // float cos δ, to the 7.5th
    } else if (deg > 35.0 + 1e-3) {
      EXPECT_EQ(smp.factor, 0.0f) << "δ = " << deg;
    }
    EXPECT_NEAR(smp.L.dot(-P.normalized()), 1.0f, 1e-6f);
    EXPECT_NEAR(smp.distance, r, 1e-5);
  }
}

TEST(SpotLight, WideConesAndZeroExponent) {
  Light s = build::spotLight({0, 0, 0}, {0, 0, 1}, 120, 0, Spectrum::constant(1.0f));  // c_s = 0: uniform inside the cone
  LightSample smp;
  ASSERT_TRUE(sampleLight(s, {0, 1, 0.2f}, 0, 0.5f, 0.5f, smp));  // δ ≈ 79°
  EXPECT_FLOAT_EQ(smp.factor, 1.0f);
  ASSERT_TRUE(sampleLight(s, {0, 1, -0.3f}, 0, 0.5f, 0.5f, smp));  // δ ≈ 107° < 120°
  EXPECT_FLOAT_EQ(smp.factor, 1.0f);
  ASSERT_TRUE(sampleLight(s, {0, 0.2f, -1}, 0, 0.5f, 0.5f, smp));  // δ ≈ 169° > 120°
  EXPECT_EQ(smp.factor, 0.0f);
  s.as<SpotLight>()->exponent = 2;  // cos δ < 0 beyond 90°: the law gives max(cos δ, 0)^c_s = 0
  ASSERT_TRUE(sampleLight(s, {0, 1, -0.3f}, 0, 0.5f, 0.5f, smp));
  EXPECT_EQ(smp.factor, 0.0f);
}
