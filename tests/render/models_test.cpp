// The local models layer against hand-evaluated formulas of spectral/models/README.md.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>

#include "spectral/models/ambient.h"
#include "spectral/models/lambert.h"
#include "spectral/models/light_sources.h"
#include "spectral/models/local_model.h"
#include "spectral/models/phong.h"
#include "spectral/models/shading_context.h"
#include "tests/support/scene_builder.h"

using namespace spectral;

namespace {
SampledSpectrum<4> ss(float a, float b, float c, float d) { return SampledSpectrum<4>(std::array<float, 4>{a, b, c, d}); }
}  // namespace

TEST(Models, AmbientIsKaTimesEa) {
  const auto L = ambient(ss(0.1f, 0.2f, 0.5f, 1.0f), ss(2, 3, 4, 5));
  EXPECT_FLOAT_EQ(L[0], 0.2f);
  EXPECT_FLOAT_EQ(L[1], 0.6f);
  EXPECT_FLOAT_EQ(L[2], 2.0f);
  EXPECT_FLOAT_EQ(L[3], 5.0f);
}

TEST(Models, LambertHasNoOneOverPiAndIsZeroBehind) {
  const auto kd = ss(0.5f, 0.25f, 1.0f, 0.0f);
  const auto I = ss(2, 2, 2, 2);
  const auto L = lambert(kd, 0.5f, I);
  EXPECT_FLOAT_EQ(L[0], 0.5f);  // 0.5 · 0.5 · 2
  EXPECT_FLOAT_EQ(L[2], 1.0f);
  EXPECT_TRUE(lambert(kd, -0.1f, I).isZero());
  EXPECT_TRUE(lambert(kd, 0.0f, I).isZero());
}

TEST(Models, PhongPowerOfCosGamma) {
  const auto ks = SampledSpectrum<4>(0.3f);
  const auto I = ss(1, 2, 3, 4);
  const auto L = phongSpecular(ks, 0.5f, 3.0f, I);
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(L[i], 0.3f * 0.125f * I[i]);
  EXPECT_TRUE(phongSpecular(ks, -0.5f, 3.0f, I).isZero());
}

// The lobe's exponent 1 skips powf (power_lobe.h): the same bits as the call, for cosines
// across (0, 1] (every 97th float there, and the ends), and so the same lobe.
TEST(Models, LobeExponentOneIsTheCosineToTheBit) {
  volatile float one = 1.0f;  // a run-time exponent: the compiler folds pow(c, 1.0f) to c itself
  std::uint32_t checked = 0;
  for (std::uint32_t b = std::bit_cast<std::uint32_t>(0x1p-126f); b <= std::bit_cast<std::uint32_t>(1.0f); b += 97, ++checked) {
    const float c = std::bit_cast<float>(b);
    ASSERT_EQ(std::bit_cast<std::uint32_t>(lobePower(c, 1.0f)), std::bit_cast<std::uint32_t>(std::pow(c, static_cast<float>(one)))) << c;
  }
  EXPECT_EQ(lobePower(1.0f, 1.0f), 1.0f);
  EXPECT_GT(checked, 10000000u);
  EXPECT_EQ(lobePower(0.5f, 2.0f), 0.25f);  // other exponents still call powf
  const auto ks = SampledSpectrum<4>(0.3f);
  const auto I = ss(1, 2, 3, 4);
  const auto L = phongSpecular(ks, 0.7f, 1.0f, I);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(L[i], 0.3f * I[i] * std::pow(0.7f, 1.0f));
}

TEST(Models, ShadingContextVectors) {
  const Imath::V3f N(0, 1, 0);
  const Imath::V3f A = Imath::V3f(1, 1, 0).normalized();
  const auto c = ShadingContext::make(N, A).withLight(Imath::V3f(-1, 1, 0).normalized());
  // R mirrors A about N; with L at the mirror direction, L·R = 1 and H = N.
  EXPECT_NEAR(c.R.x, -A.x, 1e-6);
  EXPECT_NEAR(c.R.y, A.y, 1e-6);
  EXPECT_NEAR(c.LdotR(), 1.0f, 1e-6);
  EXPECT_NEAR(c.NdotH(), 1.0f, 1e-6);
  EXPECT_NEAR(c.NdotL(), std::sqrt(0.5f), 1e-6);
}

TEST(Models, PhongLocalModelSumsDiffuseAndHighlight) {
  SurfaceCoefficients<4> c;
  c.kd = SampledSpectrum<4>(0.5f);
  c.ks = SampledSpectrum<4>(0.25f);
  c.m = 10;
  const Imath::V3f N(0, 1, 0), A = Imath::V3f(1, 1, 0).normalized();
  const auto ctx = ShadingContext::make(N, A);
  const auto I = SampledSpectrum<4>(4.0f);
  // Light at the mirror direction: 0.5·cos45°·4 + 0.25·1·4.
  const auto mirror = localLightTerm(PhongModel{}, c, ctx.withLight(Imath::V3f(-1, 1, 0).normalized()), I);
  EXPECT_NEAR(mirror[0], 0.5f * std::sqrt(0.5f) * 4 + 1.0f, 1e-5);
  // Lambert ignores k_s.
  const auto diffuse = localLightTerm(LambertModel{}, c, ctx.withLight(Imath::V3f(-1, 1, 0).normalized()), I);
  EXPECT_NEAR(diffuse[0], 0.5f * std::sqrt(0.5f) * 4, 1e-5);
  // A light below the surface gives nothing, not even a highlight.
  EXPECT_TRUE(localLightTerm(PhongModel{}, c, ctx.withLight(Imath::V3f(-1, -0.01f, 0).normalized()), I).isZero());
}

namespace {
// What reaches P from a light: its one sample (k = 0, no jitter on a point-like light).
std::optional<LightSample> incidence(const Light& l, const Imath::V3f& P) {
  LightSample s;
  if (!sampleLight(l, P, 0, 0.5f, 0.5f, s)) return std::nullopt;
  return s;
}
}  // namespace

TEST(Models, PointLightIncidenceUsesAttenuation) {
  const Light l = build::pointLight({0, 4, 0}, Spectrum::constant(1.0f), {0.5f, 0.25f, 2.0f});
  const auto inc = incidence(l, {0, 0, 3});
  ASSERT_TRUE(inc);
  EXPECT_NEAR(inc->distance, 5.0f, 1e-6);
  EXPECT_NEAR(inc->L.y, 0.8f, 1e-6);
  EXPECT_NEAR(inc->factor, 1.0f / (0.5f * 25 + 0.25f * 5 + 2), 1e-7);
  EXPECT_FALSE(incidence(l, l.as<PointLight>()->position));  // no direction at the light itself
}

TEST(Models, DirectionalAndSpotIncidence) {
  // f(∞) = 1: a directional light has no attenuation to set.
  const auto di = incidence(build::directionalLight({0, -2, 0}, Spectrum::constant(1.0f)), {5, 5, 5});
  ASSERT_TRUE(di);
  EXPECT_FLOAT_EQ(di->factor, 1.0f);
  EXPECT_NEAR(di->L.y, 1.0f, 1e-6);
  EXPECT_TRUE(std::isinf(di->distance));

  const Light s = build::spotLight({0, 0, 0}, {0, -1, 0}, 30, 2, Spectrum::constant(1.0f));
  // δ = 20°: cos²(20°); δ = 40° is outside α = 30°.
  const float d20 = 20 * std::numbers::pi_v<float> / 180;
  const auto in = incidence(s, {std::sin(d20), -std::cos(d20), 0});
  ASSERT_TRUE(in);
  EXPECT_NEAR(in->factor, std::cos(d20) * std::cos(d20), 1e-6);
  const float d40 = 40 * std::numbers::pi_v<float> / 180;
  EXPECT_EQ(incidence(s, {std::sin(d40), -std::cos(d40), 0})->factor, 0.0f);
  EXPECT_FALSE(incidence(build::ambientLight(Spectrum::constant(1.0f)), {0, 0, 0}));
}
