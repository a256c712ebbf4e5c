// The RGB lift (Jakob & Hanika 2019 sigmoid polynomials, tables from the project's optimiser).
// Colours of the lifted spectra are computed here by a 0.1 nm trapezoid integration written for
// this test from the raw CIE tables (interpolated linearly, as the renderer sees them), independent
// of the lift's own Gauss–Legendre quadrature. 0.1 nm, not 1 nm: the spectra of dark purples rise
// within ~2 nm at the ends of the range, which a 1 nm trapezoid misjudges by ~5e-4 of the colour.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "spectral/color/cie_tables.h"
#include "spectral/color/colorimetry.h"
#include "spectral/color/rgb_colorspace.h"
#include "spectral/color/rgb_to_spectrum.h"

namespace spectral {
namespace {

// Linear interpolation in a table with knots first + i·step.
double interp(const double* v, int count, double first, double step, double lambda) {
  const double p = (lambda - first) / step;
  if (p <= 0.0) return v[0];
  if (p >= count - 1) return v[count - 1];
  const int i = static_cast<int>(p);
  const double f = p - i;
  return (1.0 - f) * v[i] + f * v[i + 1];
}

// The CIE 1931 observer and an illuminant every 0.1 nm, 360–830 nm.
struct Fine {
  static constexpr int kCount = 4701;
  static double lambda(int i) { return 360.0 + 0.1 * i; }
  static double weight(int i) { return (i == 0 || i == kCount - 1) ? 0.05 : 0.1; }  // trapezoid
  std::vector<double> x, y, z, illum;
};

Fine fine(const std::function<double(double)>& illuminant) {
  const auto& o = cie::kObserverTables[0];
  Fine t;
  for (int i = 0; i < Fine::kCount; ++i) {
    const double l = Fine::lambda(i);
    t.x.push_back(interp(o.x, o.count, o.firstNm, o.stepNm, l));
    t.y.push_back(interp(o.y, o.count, o.firstNm, o.stepNm, l));
    t.z.push_back(interp(o.z, o.count, o.firstNm, o.stepNm, l));
    t.illum.push_back(illuminant(l));
  }
  return t;
}

// D65 straight from the raw CIE table (not through the lift or colorimetry code).
const Fine& d65() {
  static const Fine t = fine([](double l) {
    for (int i = 0; i < cie::kIlluminantTableCount; ++i) {
      const auto& il = cie::kIlluminantTables[i];
      if (std::string(il.name) == "D65") return interp(il.values, il.count, il.firstNm, il.stepNm, l);
    }
    throw std::runtime_error("no D65 table");
  });
  return t;
}
const Fine& acesWhite() {
  static const Spectrum s = illuminant("ACES");
  static const Fine t = fine([](double l) { return static_cast<double>(s(static_cast<float>(l))); });
  return t;
}

// Reflectance seen under the table's illuminant, Y = 1 for the perfect reflector.
Imath::V3d reflectanceXyz(const Spectrum& r, const Fine& t) {
  Imath::V3d xyz(0.0);
  double norm = 0.0;
  for (int i = 0; i < Fine::kCount; ++i) {
    const double w = Fine::weight(i) * t.illum[i];
    const double v = r(static_cast<float>(Fine::lambda(i)));
    xyz += Imath::V3d(t.x[i], t.y[i], t.z[i]) * (w * v);
    norm += w * t.y[i];
  }
  return xyz / norm;
}

// Emission: a constant spectrum 1 gives Y = 1.
Imath::V3d emissionXyz(const Spectrum& s, const Fine& t) {
  Imath::V3d xyz(0.0);
  double norm = 0.0;
  for (int i = 0; i < Fine::kCount; ++i) {
    const double w = Fine::weight(i);
    xyz += Imath::V3d(t.x[i], t.y[i], t.z[i]) * (w * s(static_cast<float>(Fine::lambda(i))));
    norm += w * t.y[i];
  }
  return xyz / norm;
}

double maxAbs(const Imath::V3d& v) { return std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z))); }

struct GridResult {
  double maxError = 0.0;
  Imath::V3d worst{0.0};
  int count = 0;   // colours checked
  int beyond = 0;  // colours off by more than 1e-3
  void add(const Imath::V3d& rgb, double e) {
    ++count;
    if (e > 1e-3) ++beyond;
    if (e > maxError) {
      maxError = e;
      worst = rgb;
    }
  }
};

// Lifts every colour of an n³ grid of [0,1]³ as a reflectance, converts it back with `toXyz`
// (Y = 1 for the perfect reflector) and hands the largest component error to `record`.
template <class ToXyz, class Record>
void roundTripGrid(const RgbColorSpace& cs, int n, ToXyz&& toXyz, Record&& record) {
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Imath::V3d rgb(double(i) / (n - 1), double(j) / (n - 1), double(k) / (n - 1));
        const Spectrum s = rgbToSpectrum(rgb, RgbSpectrumKind::Reflectance, cs);
        record(rgb, maxAbs(cs.fromXyz(toXyz(s)) - rgb));
      }
}
template <class ToXyz>
GridResult roundTripGrid(const RgbColorSpace& cs, int n, ToXyz&& toXyz) {
  GridResult g;
  roundTripGrid(cs, n, toXyz, [&](const Imath::V3d& rgb, double e) { g.add(rgb, e); });
  return g;
}

std::string str(const Imath::V3d& v) { return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")"; }

void report(const char* what, const GridResult& g) {
  std::printf("%s: max |rgb error| %.3g at rgb %s; %d of %d colours beyond 1e-3\n", what, g.maxError,
              str(g.worst).c_str(), g.beyond, g.count);
}

TEST(RgbToSpectrum, TablesExistForTheWorkingSpaces) {
  EXPECT_TRUE(hasRgbToSpectrumTable(colorSpace("lin_rec709")));
  EXPECT_TRUE(hasRgbToSpectrumTable(colorSpace("acescg")));
  EXPECT_FALSE(hasRgbToSpectrumTable(colorSpace("aces2065_1")));
}

// Issue 2: every colour of a 16³ grid of linear sRGB → reflectance → back under D65 within 1e-3.
// The largest error is at white (1,1,1): the nominal D65 white (0.3127, 0.3290) that defines the
// colour space is not exactly the chromaticity of the CIE D65 table, so the perfect reflector
// itself comes back as (1.00025, 0.99997, 0.99959) and no reflectance ≤ 1 does better.
TEST(RgbToSpectrum, RoundTripRec709Grid) {
  const GridResult g = roundTripGrid(colorSpace("lin_rec709"), 16, [](const Spectrum& s) { return reflectanceXyz(s, d65()); });
  RecordProperty("max_error", std::to_string(g.maxError));
  RecordProperty("worst_rgb", str(g.worst));
  report("lin_rec709 16^3 round trip (0.1 nm integration)", g);
  EXPECT_LE(g.maxError, 1e-3) << "worst colour " << str(g.worst);  // tolerance: the lift's round-trip target, 1e-3
}

// Dark colours keep their hue: an 8³ grid scaled to 1e-3 comes back within 1e-3 of its largest
// component (the tolerance, made relative so it says something this close to black).
TEST(RgbToSpectrum, RoundTripDarkColours) {
  const auto& cs = colorSpace("lin_rec709");
  double worst = 0.0;
  Imath::V3d worstRgb(0.0);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k) {
        if (i + j + k == 0) continue;
        const Imath::V3d rgb = Imath::V3d(i, j, k) * (1e-3 / 7.0);
        const Spectrum s = rgbToSpectrum(rgb, RgbSpectrumKind::Reflectance, cs);
        const double e = maxAbs(cs.fromXyz(reflectanceXyz(s, d65())) - rgb) / maxAbs(rgb);
        if (e > worst) {
          worst = e;
          worstRgb = rgb;
        }
      }
  std::printf("dark colours (max 1e-3): max relative error %.3g at rgb %s\n", worst, str(worstRgb).c_str());
  EXPECT_LE(worst, 1e-3) << str(worstRgb);
}

// The same through colorimetry's reflectanceToXyz, the CIE practice of summing at the 5 nm
// knots. That rule is itself off for spectra with edges as steep as the gamut's corners need
// (halving the step shrinks its error fourfold; at 5 nm it is ~1e-3 for saturated cyans), so this
// checks agreement within 2e-3, not the lift's accuracy.
TEST(RgbToSpectrum, RoundTripRec709GridWithCie5nmSummation) {
  const Spectrum d65Spectrum = illuminant("D65");
  const GridResult g = roundTripGrid(colorSpace("lin_rec709"), 16,
                                     [&](const Spectrum& s) { return reflectanceToXyz(s, d65Spectrum) / 100.0; });
  RecordProperty("max_error", std::to_string(g.maxError));
  report("lin_rec709 16^3 round trip (colorimetry, 5 nm summation)", g);
  EXPECT_LE(g.maxError, 2e-3) << "worst colour " << str(g.worst);
}

// ACEScg under the ACES white. Much of the ACEScg cube lies outside what any reflectance can show
// (its green primary is outside the spectral locus; its saturated bright reds exceed the
// MacAdam limits), so the whole grid cannot come back. The colours that correspond to the sRGB
// cube (Bradford from the ACES white to D65) are object colours and must come back within 1e-3.
TEST(RgbToSpectrum, RoundTripAcescgGrid) {
  const auto& cs = colorSpace("acescg");
  const auto& srgb = colorSpace("lin_rec709");
  const Imath::M33d toD65 = adaptationMatrix(cs.toXyz({1, 1, 1}), srgb.toXyz({1, 1, 1}), AdaptationMethod::Bradford);
  GridResult all, inSrgb;
  roundTripGrid(cs, 16, [&](const Spectrum& s) { return reflectanceXyz(s, acesWhite()); },
                [&](const Imath::V3d& rgb, double e) {
                  all.add(rgb, e);
                  const Imath::V3d v = srgb.fromXyz(mul(toD65, cs.toXyz(rgb)));
                  const double lo = std::fmin(v.x, std::fmin(v.y, v.z)), hi = std::fmax(v.x, std::fmax(v.y, v.z));
                  if (lo >= -1e-12 && hi <= 1.0 + 1e-12) inSrgb.add(rgb, e);
                });
  RecordProperty("max_error", std::to_string(all.maxError));
  RecordProperty("worst_rgb", str(all.worst));
  RecordProperty("beyond_1e-3", std::to_string(all.beyond));
  RecordProperty("max_error_srgb_part", std::to_string(inSrgb.maxError));
  report("acescg 16^3 round trip, whole cube", all);
  report("acescg 16^3 round trip, colours inside the sRGB cube", inSrgb);
  EXPECT_GT(inSrgb.count, 1000);  // the check covers a good part of the grid
  EXPECT_LE(inSrgb.maxError, 1e-3) << "worst colour " << str(inSrgb.worst);  // tolerance: the lift's round-trip target, 1e-3
  // Everything else comes back as close as a bounded reflectance allows; the fraction beyond 1e-3
  // guards against the optimiser losing colours it could reach (measured: ~1000 of 4096).
  EXPECT_LT(all.beyond, 1200);
}

// Reflectances stay in [0, 1] and are smooth: a sigmoid of a quadratic has at most one turning
// point, and no colour of the sRGB cube needs a near-step edge.
TEST(RgbToSpectrum, ReflectancesAreBoundedAndSmooth) {
  const auto& cs = colorSpace("lin_rec709");
  double steepest = 0.0;
  Imath::V3d steepestRgb(0.0);
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j)
      for (int k = 0; k < 16; ++k) {
        const Imath::V3d rgb(i / 15.0, j / 15.0, k / 15.0);
        const Spectrum s = rgbToSpectrum(rgb, RgbSpectrumKind::Reflectance, cs);
        int turns = 0, lastSign = 0;
        for (int l = 360; l <= 830; ++l) {
          const double v = s(static_cast<float>(l));
          ASSERT_GE(v, 0.0) << str(rgb) << " at " << l << " nm";
          ASSERT_LE(v, 1.0) << str(rgb) << " at " << l << " nm";
          if (l == 830) break;
          const double d = s(static_cast<float>(l + 1)) - v;
          if (std::fabs(d) > steepest) {
            steepest = std::fabs(d);
            steepestRgb = rgb;
          }
          const int sign = d > 1e-6 ? 1 : (d < -1e-6 ? -1 : 0);  // 1e-6: float noise of a flat part
          if (sign != 0 && lastSign != 0 && sign != lastSign) ++turns;
          if (sign != 0) lastSign = sign;
        }
        EXPECT_LE(turns, 1) << str(rgb);
      }
  std::printf("steepest reflectance edge: %.3g per nm at rgb %s\n", steepest, str(steepestRgb).c_str());
  // 0.1 per nm: an edge from 0 to 1 within ~10 nm would be a near step (box spectra of optimal
  // colours); Jakob & Hanika's smooth sRGB spectra need at most about 0.06 per nm.
  EXPECT_LE(steepest, 0.1) << str(steepestRgb);
}

TEST(RgbToSpectrum, GreyIsFlat) {
  const Spectrum s = rgbToSpectrum({0.5, 0.5, 0.5}, RgbSpectrumKind::Reflectance, colorSpace("lin_rec709"));
  for (int l = 360; l <= 830; l += 10)
    // 2e-3: the nominal D65 white (0.3127, 0.3290) differs slightly from the CIE D65 table's own
    // chromaticity, so the exact solution is very slightly tilted rather than flat.
    EXPECT_NEAR(s(static_cast<float>(l)), 0.5, 2e-3) << l << " nm";
}

// Unbounded: scale = 2·max, so colours brighter than 1 come back (as an unbounded reflectance).
TEST(RgbToSpectrum, UnboundedReproducesBrightColours) {
  const auto& cs = colorSpace("lin_rec709");
  for (const Imath::V3d& rgb : {Imath::V3d(2.0, 0.5, 0.25), Imath::V3d(3.0, 3.0, 3.0), Imath::V3d(0.1, 5.0, 1.0),
                               Imath::V3d(1.5, 0.0, 0.0), Imath::V3d(0.02, 0.01, 0.04), Imath::V3d(12.0, 7.0, 30.0)}) {
    const Spectrum s = rgbToSpectrum(rgb, RgbSpectrumKind::Unbounded, cs);
    const double m = maxAbs(rgb);
    EXPECT_FLOAT_EQ(s.scale(), static_cast<float>(2.0 * m)) << str(rgb);
    EXPECT_LE(s.maxValue(), 2.0 * m) << str(rgb);
    const Imath::V3d back = cs.fromXyz(reflectanceXyz(s, d65()));
    // 1e-3 relative to the largest component: the round-trip tolerance, scaled.
    EXPECT_LE(maxAbs(back - rgb), 1e-3 * m) << str(rgb) << " came back as " << str(back);
  }
  EXPECT_TRUE(rgbToSpectrum({0, 0, 0}, RgbSpectrumKind::Unbounded, cs).isZero());
}

// Illuminant: (1,1,1) is the colour space's white, as an emission with Y = 1.
TEST(RgbToSpectrum, IlluminantWhiteMatchesTheWhitePoint) {
  struct Case {
    const char* space;
    double x, y;  // white points: ITU-R BT.709 D65; ACES white, SMPTE ST 2065-1
    const Fine& (*table)();
  };
  for (const Case& c : {Case{"lin_rec709", 0.3127, 0.3290, &d65}, Case{"acescg", 0.32168, 0.33767, &acesWhite}}) {
    const auto& cs = colorSpace(c.space);
    const Spectrum s = rgbToSpectrum({1, 1, 1}, RgbSpectrumKind::Illuminant, cs);
    const Imath::V3d xyz = emissionXyz(s, c.table());
    const double sum = xyz.x + xyz.y + xyz.z;
    // 2e-5: the tolerance on white points (the lift itself is exact to ~1e-6 in rgb).
    EXPECT_NEAR(xyz.x / sum, c.x, 2e-5) << c.space;
    EXPECT_NEAR(xyz.y / sum, c.y, 2e-5) << c.space;
    EXPECT_NEAR(xyz.y, 1.0, 1e-4) << c.space;  // 1e-4: float spectrum values, 0.1 nm integration
    // Any colour: the emission's XYZ is the colour space's XYZ of rgb.
    const Imath::V3d rgb(0.9, 0.35, 0.1);
    const Imath::V3d e = emissionXyz(rgbToSpectrum(rgb * 4.0, RgbSpectrumKind::Illuminant, cs), c.table());
    EXPECT_LE(maxAbs(cs.fromXyz(e) - rgb * 4.0), 4e-3) << c.space;  // 1e-3 of each unit, scaled by 4
  }
}

TEST(RgbToSpectrum, BadInputIsRejectedWithAClearMessage) {
  const auto& cs = colorSpace("lin_rec709");
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const auto kind : {RgbSpectrumKind::Reflectance, RgbSpectrumKind::Unbounded, RgbSpectrumKind::Illuminant}) {
    for (const Imath::V3d& rgb : {Imath::V3d(-0.1, 0.5, 0.5), Imath::V3d(0.5, nan, 0.5), Imath::V3d(0.5, 0.5, inf)}) {
      try {
        (void)rgbToSpectrum(rgb, kind, cs);
        ADD_FAILURE() << "accepted " << str(rgb);
      } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("finite and non-negative"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("lin_rec709"), std::string::npos) << e.what();
      }
    }
  }
  try {
    (void)rgbToSpectrum({1.2, 0.5, 0.5}, RgbSpectrumKind::Reflectance, cs);
    ADD_FAILURE() << "accepted a reflectance above 1";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("[0, 1]"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)rgbToPolynomial({0.2, 1.5, 0.1}, cs), std::invalid_argument);
  EXPECT_THROW((void)rgbToPolynomial({0.2, -1e-9, 0.1}, cs), std::invalid_argument);
  try {
    (void)rgbToSpectrum({0.2, 0.2, 0.2}, RgbSpectrumKind::Reflectance, colorSpace("aces2065_1"));
    ADD_FAILURE() << "lifted without a table";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("aces2065_1"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)rgbToSpectrum({0, 0, 0}, RgbSpectrumKind::Reflectance, colorSpace("aces2065_1")),
               std::invalid_argument);
  EXPECT_THROW((void)rgbToSpectrum({1e300, 0, 0}, RgbSpectrumKind::Unbounded, cs), std::invalid_argument);
  // Black is valid: a zero spectrum.
  EXPECT_TRUE(rgbToSpectrum({0, 0, 0}, RgbSpectrumKind::Reflectance, cs).isZero());
}

}  // namespace
}  // namespace spectral
