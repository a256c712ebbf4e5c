// The blackbody's tabulated Planck law (spectrum.h: every 0.1 nm, linear between knots) against
// Planck's law itself: the relative error the header states, at and between the knots.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "spectral/core/spectrum.h"

using namespace spectral;

TEST(Spectrum, TabulatedPlanckIsWithinItsStatedError) {
  // The bounds: h²/8·|B''/B| for h = 0.1 nm (1.1e-5 at 1000 K, 3.5e-7 at 3200 K, 6e-8 at 6500 K),
  // plus 3e-7 for float rounding of the knots and the interpolation.
  struct Case {
    float kelvin;
    double bound;
  };
  for (const Case c : {Case{1000, 1.15e-5 + 3e-7}, Case{3200, 3.5e-7 + 3e-7}, Case{6500, 6e-8 + 3e-7}}) {
    const Spectrum b = Spectrum::blackbody(c.kelvin);
    double worst = 0.0;
    for (double l = kLambdaMin; l <= kLambdaMax; l += 0.0137) {
      const double exact = planck(static_cast<float>(l), c.kelvin);  // at the same float wavelength
      worst = std::max(worst, std::fabs(b(static_cast<float>(l)) / exact - 1.0));
    }
    EXPECT_LT(worst, c.bound) << c.kelvin << " K";
    EXPECT_GT(worst, 1e-9) << "tabulated: some error must show between the knots";
  }
  // Outside the visible range: the law itself.
  const Spectrum b = Spectrum::blackbody(3200);
  EXPECT_FLOAT_EQ(b(300.0f), static_cast<float>(planck(300.0, 3200)));
  EXPECT_FLOAT_EQ(b(900.0f), static_cast<float>(planck(900.0, 3200)));
  EXPECT_FLOAT_EQ(b(kLambdaMax), static_cast<float>(planck(kLambdaMax, 3200)));
}

// An evenly spaced table finds its segment by division (SpectrumTable::step); the same knots
// searched give the same values, at the knots, between them and outside.
TEST(Spectrum, EvenTablesIndexAsTheSearchFinds) {
  std::vector<float> lambda, value;
  for (int i = 0; i <= 106; ++i) {
    lambda.push_back(300.0f + 5.0f * static_cast<float>(i));
    value.push_back(std::sin(0.1f * static_cast<float>(i)) + 2.0f);
  }
  const Spectrum even = Spectrum::table(lambda, value);
  ASSERT_NE(even.tableData(), nullptr);
  EXPECT_FLOAT_EQ(even.tableData()->step, 5.0f);
  SpectrumTable searched;
  searched.lambda = lambda;
  searched.value = value;
  ASSERT_EQ(searched.step, 0.0f);
  for (float l = 290.0f; l <= 840.0f; l += 0.0731f) EXPECT_FLOAT_EQ(even(l), searched.eval(l)) << l;
  for (float l : lambda) EXPECT_FLOAT_EQ(even(l), searched.eval(l)) << l;
  // Uneven knots keep the search.
  EXPECT_EQ(SpectrumTable::evenStep({400.0f, 500.0f, 650.0f}), 0.0f);
  EXPECT_EQ(Spectrum::table({400.0f, 500.0f, 650.0f}, {1.0f, 2.0f, 3.0f}).tableData()->step, 0.0f);
}
