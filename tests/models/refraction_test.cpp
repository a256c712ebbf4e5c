#include "spectral/models/refraction.h"

#include <gtest/gtest.h>

#include <cmath>

#include "spectral/color/ior_catalog.h"
#include "spectral/models/fresnel.h"

using namespace spectral;
using V3 = Imath::V3f;

namespace {
constexpr double kPi = 3.14159265358979323846;
double deg(double r) { return r * 180.0 / kPi; }
double rad(double d) { return d * kPi / 180.0; }

// Incident direction (pointing away from the surface, as A) at angle theta from the normal +z.
V3 incident(double thetaDeg) {
  return V3(static_cast<float>(std::sin(rad(thetaDeg))), 0.0f, static_cast<float>(std::cos(rad(thetaDeg))));
}
}  // namespace

// Snell: n1 sin η = n2 sin ψ. Reference angles from asin in double; 2e-5 rad covers float
// rounding of the direction components (a few ulp of 1 ≈ 1e-7, amplified by 1/cos ψ ≤ 3 here).
TEST(Refraction, SnellAnglesAirToGlassAndWater) {
  const V3 n(0, 0, 1);
  for (double n2 : {1.5, 1.333, 2.417}) {
    for (double theta : {0.0, 10.0, 30.0, 45.0, 60.0, 80.0, 89.0}) {
      V3 t;
      ASSERT_TRUE(refract(incident(theta), n, 1.0f, static_cast<float>(n2), t)) << theta;
      EXPECT_NEAR(t.length(), 1.0f, 1e-6f);
      EXPECT_LT(t.z, 0.0f);         // into the second medium
      EXPECT_LE(t.x, 0.0f);         // continues across the normal, away from wi's side
      EXPECT_NEAR(t.y, 0.0f, 1e-7f);  // stays in the plane of incidence
      const double psi = std::atan2(-static_cast<double>(t.x), -static_cast<double>(t.z));
      EXPECT_NEAR(psi, std::asin(std::sin(rad(theta)) / n2), 2e-5) << "n2 " << n2 << " theta " << theta;
    }
  }
  // A classic figure: air to glass 1.5 at 30° refracts to asin(1/3) = 19.4712°.
  V3 t;
  ASSERT_TRUE(refract(incident(30.0), n, 1.0f / 1.5f, t));
  EXPECT_NEAR(deg(std::atan2(-t.x, -t.z)), 19.4712, 1e-3);
}

TEST(Refraction, NormalIncidencePassesStraight) {
  V3 t;
  ASSERT_TRUE(refract(V3(0, 0, 1), V3(0, 0, 1), 1.0f / 1.5f, t));
  EXPECT_NEAR(t.x, 0.0f, 1e-7f);
  EXPECT_NEAR(t.y, 0.0f, 1e-7f);
  EXPECT_NEAR(t.z, -1.0f, 1e-7f);
}

// Glass (1.5) → air: critical angle asin(1/1.5) = 41.8103°. Total internal reflection exactly at
// it and beyond; just below it (0.001° = 1.7e-5 rad, far outside the 2e-7 rad float band
// documented in refraction.h) the ray still refracts, nearly grazing.
TEST(Refraction, TotalInternalReflectionAtTheCriticalAngle) {
  const V3 n(0, 0, 1);
  for (double n1 : {1.5, 1.333, 1.78472, 2.417}) {
    const double critical = deg(std::asin(1.0 / n1));
    V3 t(7, 7, 7);
    EXPECT_FALSE(refract(incident(critical), n, static_cast<float>(n1), 1.0f, t)) << n1;
    EXPECT_EQ(t, V3(7, 7, 7));  // untouched on total reflection
    EXPECT_FALSE(refract(incident(critical + 0.001), n, static_cast<float>(n1), 1.0f, t)) << n1;
    EXPECT_FALSE(refract(incident(60.0 + critical / 2), n, static_cast<float>(n1), 1.0f, t)) << n1;
    ASSERT_TRUE(refract(incident(critical - 0.001), n, static_cast<float>(n1), 1.0f, t)) << n1;
    EXPECT_GT(deg(std::atan2(-t.x, -t.z)), 88.0);
    // At the critical angle the Fresnel reflectance is 1 (consistent with refract()).
    EXPECT_EQ(fresnelDielectric(static_cast<float>(std::cos(rad(critical))), static_cast<float>(n1), 1.0f), 1.0f);
    float cosT = -1.0f;
    EXPECT_FALSE(refractedCos(static_cast<float>(std::cos(rad(critical))), static_cast<float>(n1), cosT));
    EXPECT_EQ(cosT, 0.0f);
  }
  EXPECT_NEAR(deg(std::asin(criticalSin(1.5f, 1.0f))), 41.8103, 1e-4);
}

TEST(Refraction, PerWavelengthMaskMarksTotallyReflectedWavelengths) {
  // eta = n1/n2 per wavelength; at 45° total reflection needs eta > √2.
  SampledSpectrum<4> eta(std::array<float, 4>{1.2f, 1.5f, 1.41f, 1.6f});
  SampledSpectrum<4> cosT;
  const unsigned mask = refractedCos(static_cast<float>(std::cos(rad(45.0))), eta, cosT);
  EXPECT_EQ(mask, 0b1010u);
  EXPECT_EQ(cosT[1], 0.0f);
  EXPECT_NEAR(cosT[0], std::sqrt(1.0 - 1.44 * 0.5), 1e-6);
}

// A 60° N-BK7 prism traced with refract() (two refractions per ray, incidence scanned in 0.001°
// steps): the minimum deviation per wavelength matches δ_min = 2·asin(n(λ)·sin(A/2)) − A within
// 0.05°. The scan step bounds the position error of the minimum; the deviation is
// quadratic there, so the measured minimum is within ~1e-6° of the true one.
TEST(Refraction, PrismMinimumDeviationFollowsDispersion) {
  const Ior bk7 = namedIor("N-BK7");
  const double apex = rad(60.0);
  const V3 face1(static_cast<float>(-std::cos(apex / 2)), static_cast<float>(std::sin(apex / 2)), 0.0f);
  const V3 face2(static_cast<float>(std::cos(apex / 2)), static_cast<float>(std::sin(apex / 2)), 0.0f);
  double previous = 0.0;
  for (double lambda : {404.66, 486.13, 587.56, 656.27, 768.2}) {
    const float n = static_cast<float>(bk7.n(lambda));
    double best = 1e9;
    for (double alpha = 0.0; alpha <= 40.0; alpha += 0.001) {
      const V3 d0(static_cast<float>(std::cos(rad(alpha))), static_cast<float>(std::sin(rad(alpha))), 0.0f);
      V3 t1, t2;
      if (!refract(-d0, face1, 1.0f, n, t1)) continue;
      if (!refract(-t1, -face2, n, 1.0f, t2)) continue;
      const double dev = std::atan2(static_cast<double>(d0.cross(t2).length()), static_cast<double>(d0.dot(t2)));
      best = std::min(best, dev);
    }
    const double expected = 2.0 * std::asin(n * std::sin(apex / 2)) - apex;
    EXPECT_NEAR(deg(best), deg(expected), 0.05) << lambda << " nm";
    EXPECT_NEAR(deg(best), deg(expected), 1e-3) << lambda << " nm";  // what float tracing actually gives
    if (previous != 0.0) {
      EXPECT_LT(best, previous) << "deviation must fall with λ (normal dispersion)";
    }
    previous = best;
  }
}
