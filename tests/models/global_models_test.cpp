// The global models' formulas (spectral/models: beer.h, transmission_highlight.h, whitted.h,
// hall.h) against their closed forms, and a stress sweep: every output finite and non-negative
// for n up to 4, grazing incidence and both sides of the interface.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "spectral/models/beer.h"
#include "spectral/models/fresnel.h"
#include "spectral/models/hall.h"
#include "spectral/models/refraction.h"
#include "spectral/models/transmission_highlight.h"
#include "spectral/models/whitted.h"

using namespace spectral;
using V3 = Imath::V3f;

TEST(Beer, ExponentialPerWavelength) {
  const SampledSpectrum<4> a(std::array<float, 4>{0.0f, 0.1f, 1.0f, 3.0f});
  const auto t = beerTransmittance(a, 2.5f);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(t[i], std::exp(-a[i] * 2.5), 1e-7);
  // An endless segment: nothing left where a > 0, everything where a = 0 (never NaN).
  const auto inf = beerTransmittance(a, std::numeric_limits<float>::infinity());
  EXPECT_EQ(inf[0], 1.0f);
  for (int i = 1; i < 4; ++i) EXPECT_EQ(inf[i], 0.0f);
  EXPECT_EQ(beerTransmittance(1.0f, 0.0f), 1.0f);
}

TEST(Beer, FilterFactorIsFToTheDistance) {
  EXPECT_NEAR(filterFactor(0.8f, 3.0f), std::pow(0.8, 3.0), 1e-7);
  EXPECT_NEAR(filterFactor(0.5f, 0.5f), std::sqrt(0.5), 1e-7);
  EXPECT_EQ(filterFactor(1.0f, 1e30f), 1.0f);
  EXPECT_EQ(filterFactor(0.0f, 0.0f), 1.0f);
  EXPECT_EQ(filterFactor(0.0f, 1.0f), 0.0f);
  EXPECT_EQ(filterFactor(0.9f, std::numeric_limits<float>::infinity()), 0.0f);
}

TEST(TransmissionHighlight, KtCosPowerP) {
  const SampledSpectrum<4> kt(0.6f), I(std::array<float, 4>{1, 2, 3, 4});
  const auto h = transmissionHighlight(kt, std::cos(0.3f), 12.0f, I);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(h[i], 0.6 * std::pow(std::cos(0.3), 12.0) * I[i], 1e-6);
  EXPECT_EQ(transmissionHighlight(kt, -0.2f, 12.0f, I)[2], 0.0f);
  EXPECT_NEAR(transmissionHighlight(kt, 1.0f, 12.0f, I)[3], 2.4f, 1e-6f);  // the light along T
}

TEST(TransmissionHighlight, HallHalfVectorIsTheNormalAtPerfectRefraction) {
  const V3 N(0, 0, 1);
  for (auto [nLight, nView] : {std::pair{1.5f, 1.0f}, std::pair{1.0f, 1.5f}, std::pair{2.4f, 1.33f}}) {
    for (float thetaDeg : {0.0f, 10.0f, 25.0f, 40.0f}) {
      // The viewer at angle theta on N's side; the light on the far side where Snell sends it:
      // light travels along −L, crosses into the viewer's medium and leaves along A.
      const float th = thetaDeg * std::numbers::pi_v<float> / 180.0f;
      const V3 A(std::sin(th), 0.0f, std::cos(th));
      V3 T;  // the refracted viewing ray, into the light's medium: the light lies along it
      if (!refract(A, N, nView / nLight, T)) continue;
      const V3 Hp = hallHalfVector(T, A, nLight, nView);
      EXPECT_NEAR(std::fabs(Hp.dot(N)), 1.0f, 1e-5f) << nLight << " " << nView << " " << thetaDeg;
      // Away from the refracted direction the cosine falls.
      const V3 off = (T + V3(0.3f, 0.0f, 0.0f)).normalized();
      EXPECT_LT(std::fabs(hallHalfVector(off, A, nLight, nView).dot(N)), 0.999f);
    }
  }
  // Equal indices and the light straight behind: no interface, no vector.
  EXPECT_EQ(hallHalfVector(V3(0, 0, -1), V3(0, 0, 1), 1.0f, 1.0f).length(), 0.0f);
}

TEST(WhittedModel, LightTermAndSpecularSum) {
  const ShadingContext c = ShadingContext::make(V3(0, 0, 1), V3(0, 0, 1)).withLight(V3(0.6f, 0.0f, 0.8f));
  const SampledSpectrum<4> kd(0.5f), ks(0.3f), I(2.0f);
  const float nh = c.NdotH();
  const auto t = whittedLightTerm(kd, ks, 10.0f, c, I);
  EXPECT_NEAR(t[0], 0.5 * 0.8 * 2.0 + 0.3 * std::pow(nh, 10.0) * 2.0, 1e-6);
  // A light behind the surface brings nothing.
  EXPECT_EQ(whittedLightTerm(kd, ks, 10.0f, c.withLight(V3(0, 0, -1)), I)[1], 0.0f);
  const auto s = whittedSpecular(ks, SampledSpectrum<4>(4.0f), SampledSpectrum<4>(0.5f), SampledSpectrum<4>(6.0f));
  EXPECT_NEAR(s[0], 0.3 * 4.0 + 0.5 * 6.0, 1e-6);
}

TEST(HallModel, TermsAsWritten) {
  const ShadingContext c = ShadingContext::make(V3(0, 0, 1), V3(0, 0, 1)).withLight(V3(0.6f, 0.0f, 0.8f));
  const SampledSpectrum<4> kd(0.5f), ks(0.9f), I(2.0f), Rf(0.1f);
  const auto t = hallLightTerm(kd, ks, 10.0f, c, Rf, I);
  EXPECT_NEAR(t[0], 0.5 * 0.8 * 2.0 + 0.9 * std::pow(c.NdotH(), 10.0) * 0.1 * 2.0, 1e-6);
  const auto r = hallReflected(ks, Rf, SampledSpectrum<4>(0.8f), 2.0f, SampledSpectrum<4>(5.0f));
  EXPECT_NEAR(r[0], 0.9 * 0.1 * 0.64 * 5.0, 1e-6);
  const auto tr = hallTransmitted(SampledSpectrum<4>(0.7f), SampledSpectrum<4>(0.9f), SampledSpectrum<4>(0.5f), 3.0f,
                                  SampledSpectrum<4>(5.0f));
  EXPECT_NEAR(tr[0], 0.7 * 0.9 * 0.125 * 5.0, 1e-6);
}

TEST(GlobalModelsStress, FiniteAndNonNegativeForNUpTo4AndGrazingAngles) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  int evaluated = 0;
  for (int it = 0; it < 20000; ++it) {
    SampledSpectrum<4> n1, n2;
    for (int i = 0; i < 4; ++i) {
      n1[i] = 1.0f + 3.0f * u(rng);
      n2[i] = 1.0f + 3.0f * u(rng);
    }
    // Incidence from head-on to grazing, including the last float before 90°.
    const float cosI = it % 10 == 0 ? 1e-7f : it % 10 == 1 ? 0.0f : u(rng);
    const auto Rf = fresnelDielectric(cosI, n1, n2);
    const auto Tf = fresnelTransmittance(Rf);
    for (int i = 0; i < 4; ++i) {
      ASSERT_TRUE(std::isfinite(Rf[i]) && Rf[i] >= 0.0f && Rf[i] <= 1.0f) << n1[i] << " " << n2[i] << " " << cosI;
      ASSERT_TRUE(Tf[i] >= 0.0f && Tf[i] <= 1.0f);
    }
    const float s = std::sqrt(std::max(0.0f, 1.0f - cosI * cosI));
    const V3 A(s, 0.0f, cosI), N(0, 0, 1);
    const V3 L = V3(u(rng) - 0.5f, u(rng) - 0.5f, -u(rng)).normalized();  // beyond the surface
    const auto cosHN = hallHalfVectorCos(L, A, N, n2, n1);
    const SampledSpectrum<4> k(u(rng)), I(10.0f * u(rng));
    const float m = 1.0f + 200.0f * u(rng);
    const auto h = hallTransmittedHighlight(k, cosHN, m, Tf, I);
    const ShadingContext c = ShadingContext::make(N, A).withLight(V3(-L.x, -L.y, -L.z));
    const auto lt = hallLightTerm(k, k, m, c, Rf, I) + whittedLightTerm(k, k, m, c, I);
    const auto refl = hallReflected(k, Rf, SampledSpectrum<4>(u(rng)), 1e3f * u(rng), I);
    V3 T(0.0f);
    const bool refracts = refract(A, N, n1[0] / n2[0], T);
    const auto th = transmissionHighlight(k, refracts ? T.dot(L) : 0.0f, m, I);
    for (const auto* x : {&cosHN, &h, &lt, &refl, &th})
      for (int i = 0; i < 4; ++i) ASSERT_TRUE(std::isfinite((*x)[i]) && (*x)[i] >= 0.0f) << it;
    if (refracts) {
      ASSERT_TRUE(std::isfinite(T.x) && std::isfinite(T.z) && T.z <= 0.0f);
    }
    ++evaluated;
  }
  EXPECT_EQ(evaluated, 20000);
}
