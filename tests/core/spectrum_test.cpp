// The blackbody's tabulated Planck law (spectrum.h: every 0.1 nm, linear between knots) against
// Planck's law itself: the relative error the header states, at and between the knots.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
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

// A table whose knots lie on a 1, 0.5 or 0.1 nm grid inside the visible range is evaluated
// there from that grid (Spectrum::Grid): the same piecewise-linear function, to float rounding
// (a few ulps of the values, which are of order 1 here: 1e-6), and exactly at knots that are
// grid points in float. Tables
// off every grid, and zero-outside tables that end inside the visible range, keep their knots.
TEST(Spectrum, TablesOnAGridEvaluateAsTheirKnots) {
  struct Case {
    std::vector<float> lambda, value;
    float step;  // the grid expected, 0 for none
    bool zeroOutside = false;
  };
  const Case cases[] = {
      {{400, 600, 700}, {0.1f, 0.2f, 0.5f}, 1.0f},               // the bench scene's reflectance
      {{300, 412.5f, 555, 900}, {0.3f, 0.9f, 0.05f, 0.7f}, 0.5f},  // knots outside don't count
      {{380.2f, 500, 731.7f}, {1.0f, 2.0f, 1.5f}, 0.1f},
      {{400.03f, 500, 650}, {1.0f, 2.0f, 3.0f}, 0.0f},             // off every grid
      {{380, 500, 780}, {1.0f, 2.0f, 3.0f}, 0.0f, true},           // drops to 0 at 380 and 780
      {{350, 500, 840}, {1.0f, 2.0f, 3.0f}, 1.0f, true},           // covers the visible range
  };
  for (const Case& c : cases) {
    const Spectrum s = Spectrum::table(c.lambda, c.value, c.zeroOutside);
    EXPECT_FLOAT_EQ(s.gridStep(), c.step) << c.lambda[1];
    SpectrumTable knots;
    knots.lambda = c.lambda;
    knots.value = c.value;
    knots.zeroOutside = c.zeroOutside;
    for (float l = 340.0f; l <= 850.0f; l += 0.0731f) EXPECT_NEAR(s(l), knots.eval(l), 1e-6f) << l;
    // At the knots exactly where they are grid points in float too (1 and 0.5 nm grids).
    if (c.step != 0.1f) {
      for (float l : c.lambda) EXPECT_EQ(s(l), knots.eval(l)) << l;
    }
    // The renderer's paths (sample, evalMany) give the same values.
    std::array<float, 8> ls{360.0f, 399.5f, 400.0f, 455.55f, 600.0f, 699.99f, 829.9f, 830.0f}, out{};
    s.evalMany(ls.data(), out.data(), 8);
    SampledWavelengths<8> w;
    w.lambda = ls;
    const SampledSpectrum<8> sampled = s.sample(w);
    for (int i = 0; i < 8; ++i) {
      EXPECT_EQ(out[i], s(ls[i])) << ls[i];
      EXPECT_EQ(sampled[i], s(ls[i])) << ls[i];
    }
  }
}

// sameAs: a copy (a material whose k_a is its k_d) is the same; another scale, kind or table is
// not, even with equal values.
TEST(Spectrum, SameAsMeansTheSameConstruction) {
  const Spectrum t = Spectrum::table({400, 600, 700}, {0.1f, 0.2f, 0.5f});
  const Spectrum copy = t;
  EXPECT_TRUE(copy.sameAs(t));
  EXPECT_FALSE(t.scaled(2.0f).sameAs(t));
  EXPECT_FALSE(Spectrum::table({400, 600, 700}, {0.1f, 0.2f, 0.5f}).sameAs(t));  // another table
  EXPECT_TRUE(Spectrum::constant(0.3f).sameAs(Spectrum::constant(0.3f)));
  EXPECT_FALSE(Spectrum::constant(0.3f).sameAs(Spectrum::constant(0.4f)));
  EXPECT_TRUE(Spectrum::blackbody(3200).sameAs(Spectrum::blackbody(3200)));
  EXPECT_FALSE(Spectrum::blackbody(3200).sameAs(Spectrum::blackbody(3201)));
}
