// Spectra to XYZ, white points, CIELAB, luminance and CCT against published values.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "spectral/color/colorimetry.h"

using namespace spectral;

namespace {

// ISO/CIE 11664-1:2019 gives check sums of its 1 nm tables (360–830 nm), i.e. ∫x̄, ∫ȳ, ∫z̄ in nm:
//   1931 2°:  106.865469489595, 106.856917101172, 106.892251278636
//   1964 10°: 116.648519508908, 116.661877102312, 116.673980514647
// The 5 nm rule here sums the 5 nm table (a subset of the 1 nm knots) times 5 nm; for curves this
// smooth the two differ by the trapezoid rule's O(h²·f'') error, measured at ≤ 2·10⁻⁵ relative, so
// 5·10⁻⁵ relative is the tolerance.
TEST(Colorimetry, CmfIntegralsMatchTheIsoCieCheckSums) {
  const double ref1931[3] = {106.865469489595, 106.856917101172, 106.892251278636};
  const double ref1964[3] = {116.648519508908, 116.661877102312, 116.673980514647};
  for (int o = 0; o < 2; ++o) {
    const Observer obs = o == 0 ? Observer::CIE1931_2deg : Observer::CIE1964_10deg;
    const double* ref = o == 0 ? ref1931 : ref1964;
    for (int a = 0; a < 3; ++a) {
      double sum = 0.0;
      for (int k = 0; k < 95; ++k) sum += cmf(obs, a)(360.0f + 5.0f * k) * 5.0;
      EXPECT_NEAR(sum / ref[a], 1.0, 5e-5) << observerName(obs) << " axis " << a;
    }
    EXPECT_NEAR(cmfYIntegral(obs) / ref[1], 1.0, 5e-5);
  }
}

TEST(Colorimetry, ConstantEmissionGivesYOneAndNearlyEqualEnergyWhite) {
  for (Observer o : {Observer::CIE1931_2deg, Observer::CIE1964_10deg}) {
    const Imath::V3d xyz = emissionToXyz(Spectrum::constant(1.0f), o);
    EXPECT_NEAR(xyz.y, 1.0, 1e-12);
    // Illuminant E is at x = y = 1/3 by the construction of both observers; the tables' rounding
    // leaves the 5 nm sums unequal by up to 4·10⁻⁴ relative, hence 1e-4 in x and y.
    const Chromaticity c = xyOf(xyz);
    EXPECT_NEAR(c.x, 1.0 / 3.0, 1e-4);
    EXPECT_NEAR(c.y, 1.0 / 3.0, 1e-4);
  }
}

// The white points CIE 015 states: D65 (0.31270, 0.32900) and A (0.44758, 0.40745)
// for the 1931 observer, each within 2e-5 (the requirement).
TEST(Colorimetry, WhitePointsOfD65AndA) {
  const Chromaticity d65 = xyOf(whiteXyz(illuminant("D65")));
  EXPECT_NEAR(d65.x, 0.31270, 2e-5);
  EXPECT_NEAR(d65.y, 0.32900, 2e-5);
  const Chromaticity a = xyOf(whiteXyz(illuminant("A")));
  EXPECT_NEAR(a.x, 0.44758, 2e-5);
  EXPECT_NEAR(a.y, 0.40745, 2e-5);
}

// CIE 015:2004 Table T.3 (chromaticities of the standard illuminants), published to five decimals,
// as reproduced in colour-science's dataset colour/colorimetry/datasets/illuminants/
// chromaticity_coordinates.py: 2° D50 (0.34567, 0.35851), D65 (0.31272, 0.32903); 10° A, D50, D55,
// D65, D75. The CIE summed 1 nm data; the 5 nm rule here differs from that by up to 2.5e-5
// (measured), hence 3e-5.
TEST(Colorimetry, WhitePointsOfTheStandardIlluminantsBothObservers) {
  struct Ref {
    const char* name;
    Observer o;
    double x, y;
  };
  const Ref refs[] = {{"D50", Observer::CIE1931_2deg, 0.34567, 0.35851},
                      {"D65", Observer::CIE1931_2deg, 0.31272, 0.32903},
                      {"A", Observer::CIE1964_10deg, 0.45117, 0.40594},
                      {"D50", Observer::CIE1964_10deg, 0.34773, 0.35952},
                      {"D55", Observer::CIE1964_10deg, 0.33412, 0.34877},
                      {"D65", Observer::CIE1964_10deg, 0.31382, 0.33100},
                      {"D75", Observer::CIE1964_10deg, 0.29968, 0.31740}};
  for (const auto& r : refs) {
    SCOPED_TRACE(std::string(r.name) + " " + observerName(r.o));
    const Chromaticity c = xyOf(whiteXyz(illuminant(r.name), r.o));
    EXPECT_NEAR(c.x, r.x, 3e-5);
    EXPECT_NEAR(c.y, r.y, 3e-5);
  }
}

TEST(Colorimetry, PerfectReflectorHasYHundredAndTheWhitesChromaticity) {
  for (const char* n : {"D65", "A", "F11", "D50"}) {
    const Spectrum ill = illuminant(n);
    const Imath::V3d xyz = reflectanceToXyz(Spectrum::constant(1.0f), ill);
    const Imath::V3d w = whiteXyz(ill) * 100.0;
    EXPECT_NEAR(xyz.y, 100.0, 1e-9) << n;
    EXPECT_NEAR(xyz.x, w.x, 1e-9) << n;
    EXPECT_NEAR(xyz.z, w.z, 1e-9) << n;
    // A grey of 0.5 gives half of it: reflectanceToXyz is linear in the reflectance.
    EXPECT_NEAR(reflectanceToXyz(Spectrum::constant(0.5f), ill).y, 50.0, 1e-9) << n;
  }
  EXPECT_THROW(whiteXyz(Spectrum::constant(0.0f)), std::invalid_argument);
  EXPECT_THROW(reflectanceToXyz(Spectrum::constant(1.0f), Spectrum::constant(0.0f)), std::invalid_argument);
}

TEST(Colorimetry, LabOfTheWhiteIsHundredZeroZero) {
  for (const char* n : {"D65", "A", "F2", "E"}) {
    const Spectrum ill = illuminant(n);
    const Imath::V3d w = whiteXyz(ill) * 100.0;
    const Imath::V3d lab = xyzToLab(reflectanceToXyz(Spectrum::constant(1.0f), ill), w);
    EXPECT_NEAR(lab.x, 100.0, 1e-9) << n;
    EXPECT_NEAR(lab.y, 0.0, 1e-9) << n;
    EXPECT_NEAR(lab.z, 0.0, 1e-9) << n;
  }
}

// Closed forms of the CIELAB definition: with X/Xn = 0.6³, Y/Yn = 0.5³, Z/Zn = 0.7³ the cube roots
// are exact, L* = 116·0.5 − 16 = 42, a* = 500·(0.6 − 0.5) = 50, b* = 200·(0.5 − 0.7) = −40. Below
// (6/29)³ the linear segment gives L* = (29/3)³·Y/Yn = 903.2963·Y/Yn (CIE 015:2004: κ ≈ 903.3).
TEST(Colorimetry, LabClosedForms) {
  const Imath::V3d w(95.047, 100.0, 108.883);
  const Imath::V3d lab = xyzToLab({w.x * 0.216, w.y * 0.125, w.z * 0.343}, w);
  EXPECT_NEAR(lab.x, 42.0, 1e-12);
  EXPECT_NEAR(lab.y, 50.0, 1e-12);
  EXPECT_NEAR(lab.z, -40.0, 1e-12);
  const double t = 0.001;
  EXPECT_NEAR(xyzToLab(w * t, w).x, 24389.0 / 27.0 * t, 1e-12);
  // Continuous at the threshold (6/29)³: L* = 116·6/29 − 16 = 8.
  const double th = std::pow(6.0 / 29.0, 3);
  EXPECT_NEAR(xyzToLab(w * th, w).x, 8.0, 1e-9);
  EXPECT_NEAR(xyzToLab(w * (th * (1 + 1e-9)), w).x, 8.0, 1e-6);
}

TEST(Colorimetry, ChromaticityRoundTrips) {
  const Imath::V3d xyz(41.24, 21.26, 1.93);
  const Chromaticity c = xyOf(xyz);
  const Imath::V3d back = xyYToXyz(c, xyz.y);
  EXPECT_NEAR(back.x, xyz.x, 1e-12);
  EXPECT_NEAR(back.z, xyz.z, 1e-12);
  const Chromaticity black = xyOf(Imath::V3d(0.0));
  EXPECT_EQ(black.x, 0.0);
  EXPECT_EQ(black.y, 0.0);
  // CIE 1960 u, v of D65 (0.3127, 0.3290): u = 4x/(−2x + 12y + 3), v = 6y/(−2x + 12y + 3).
  const Chromaticity uv = uvOf(xyYToXyz({0.3127, 0.3290}));
  const double d = -2 * 0.3127 + 12 * 0.3290 + 3;
  EXPECT_NEAR(uv.x, 4 * 0.3127 / d, 1e-12);
  EXPECT_NEAR(uv.y, 6 * 0.3290 / d, 1e-12);
}

// Photometry: radiation at 555 nm (540 THz) has a luminous efficacy of 683 lm/W by the SI definition
// of the candela, and ȳ(555 nm) = 1.0 in the CIE table. A triangle of peak 1 W·sr⁻¹·m⁻²·nm⁻¹ at
// 555 nm, zero at 550 and 560 nm, is seen only at the 555 nm knot: 683 · 1 · 5 nm = 3415 cd/m².
TEST(Colorimetry, LuminanceFollowsTheCandelaDefinition) {
  const Spectrum spike = Spectrum::table({550.0f, 555.0f, 560.0f}, {0.0f, 1.0f, 0.0f}, true);
  EXPECT_NEAR(luminance(spike), 3415.0, 1e-9);
  EXPECT_NEAR(luminance(Spectrum::constant(1.0f)), 683.0 * cmfYIntegral(Observer::CIE1931_2deg), 1e-9);
}

// CCT: a Planckian radiator is its own CCT (Duv 0); D65 has CCT ≈ 6504 K (the CIE's nominal value,
// 6500·1.4388/1.4380 = 6503.6 K) and lies above the locus by Duv ≈ +0.0032 (a widely quoted value);
// A is Planck at 2848 K with c2 = 1.435·10⁻² m·K, i.e. 2855.5 K with today's c2.
TEST(Colorimetry, CorrelatedColourTemperature) {
  for (double t : {1500.0, 2856.0, 4000.0, 6500.0, 10000.0, 25000.0}) {
    const auto c = correlatedColorTemperature(emissionToXyz(Spectrum::blackbody(static_cast<float>(t))));
    EXPECT_TRUE(c.valid) << t;
    // Golden-section search to 1e-9 mired; the float temperature of the spectrum limits it.
    EXPECT_NEAR(c.kelvin / t, 1.0, 1e-5) << t;
    EXPECT_NEAR(c.duv, 0.0, 1e-6) << t;
  }
  const auto d65 = correlatedColorTemperature(whiteXyz(illuminant("D65")));
  EXPECT_TRUE(d65.valid);
  EXPECT_NEAR(d65.kelvin, 6504.0, 2.0);
  EXPECT_NEAR(d65.duv, 0.0032, 3e-4);
  const auto a = correlatedColorTemperature(whiteXyz(illuminant("A")));
  EXPECT_NEAR(a.kelvin, 2855.5, 1.5);
  // Far from the locus: a saturated green has no CCT.
  const auto green = correlatedColorTemperature(xyYToXyz({0.25, 0.65}));
  EXPECT_FALSE(green.valid);
  EXPECT_GT(std::abs(green.duv), 0.05);
}

TEST(Colorimetry, ObserverNames) {
  EXPECT_EQ(parseObserver("1931"), Observer::CIE1931_2deg);
  EXPECT_EQ(parseObserver("1964"), Observer::CIE1964_10deg);
  EXPECT_EQ(parseObserver("10"), Observer::CIE1964_10deg);
  EXPECT_THROW(parseObserver("1976"), std::invalid_argument);
  EXPECT_THROW(cmf(Observer::CIE1931_2deg, 3), std::invalid_argument);
}

}  // namespace
