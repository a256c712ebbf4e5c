#include "spectral/core/wavelengths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "spectral/core/spectrum.h"

using namespace spectral;

TEST(Wavelengths, HeroRotationCoversRangeEvenly) {
  auto w = SampledWavelengths<8>::sampleUniform(0.3f);
  for (int i = 0; i < 8; ++i) {
    EXPECT_GE(w.lambda[i], kLambdaMin);
    EXPECT_LT(w.lambda[i], kLambdaMax);
    EXPECT_FLOAT_EQ(w.pdf[i], 1.0f / kLambdaRange);
  }
  // Consecutive wavelengths are one eighth of the range apart (mod the range).
  for (int i = 1; i < 8; ++i) {
    float d = w.lambda[i] - w.lambda[i - 1];
    if (d < 0) d += kLambdaRange;
    EXPECT_NEAR(d, kLambdaRange / 8, 1e-3);
  }
}

TEST(Wavelengths, VisiblePdfIntegratesToOne) {
  double sum = 0;
  const int n = 47000;
  for (int i = 0; i < n; ++i) sum += visible_pdf::pdf(kLambdaMin + (i + 0.5f) * kLambdaRange / n);
  EXPECT_NEAR(sum * kLambdaRange / n, 1.0, 1e-5);
}

TEST(Wavelengths, VisibleSamplingInvertsCdf) {
  // The sample for u must have CDF(u) = u: check by numeric integration of the pdf.
  for (float u : {0.1f, 0.5f, 0.9f}) {
    const float l = visible_pdf::sample(u);
    double cdf = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) cdf += visible_pdf::pdf(kLambdaMin + (i + 0.5) * (l - kLambdaMin) / n);
    EXPECT_NEAR(cdf * (l - kLambdaMin) / n, u, 1e-4);
  }
}

TEST(Wavelengths, TerminateSecondaryKeepsEstimateUnbiased) {
  auto w = SampledWavelengths<4>::sampleUniform(0.0f);
  const float p0 = w.pdf[0];
  w.terminateSecondary();
  EXPECT_TRUE(w.secondaryTerminated());
  EXPECT_FLOAT_EQ(w.pdf[0], p0 / 4);
  EXPECT_EQ(w.pdf[1], 0.0f);
}

TEST(Spectrum, TableInterpolatesAndHoldsOrZeroes) {
  auto s = Spectrum::table({400, 500}, {1, 3});
  EXPECT_FLOAT_EQ(s(450), 2.0f);
  EXPECT_FLOAT_EQ(s(380), 1.0f);
  auto z = Spectrum::table({400, 500}, {1, 3}, true);
  EXPECT_FLOAT_EQ(z(380), 0.0f);
  EXPECT_FLOAT_EQ(z(500), 3.0f);
  EXPECT_THROW(Spectrum::table({500, 400}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(Spectrum::table({400, 500}, {1, NAN}), std::invalid_argument);
}

TEST(Spectrum, SampleMatchesPointwise) {
  auto s = Spectrum::blackbody(3200).scaled(2.0f);
  auto w = SampledWavelengths<16>::sampleUniform(0.7f);
  auto v = s.sample(w);
  for (int i = 0; i < 16; ++i) EXPECT_FLOAT_EQ(v[i], s(w.lambda[i]));
}

// The tabulated visible sampling: its density is that of the samples it draws (a histogram of
// stratified draws matches it within the bins' counting error), and it stays within 3 % of the
// analytic density it tabulates (1024 knots: the piecewise-constant fit's spread, measured 2.6 %
// at the tails, where one segment spans several nm).
TEST(Wavelengths, TabulatedVisibleDensityIsTheSamplesDensity) {
  const int bins = 47, draws = 470000;
  std::vector<double> count(bins, 0.0);
  for (int i = 0; i < draws; ++i) {
    const float l = visible_pdf::sample((static_cast<float>(i) + 0.5f) / draws);
    count[std::min(bins - 1, static_cast<int>((l - kLambdaMin) / kLambdaRange * bins))] += 1.0;
  }
  for (int b = 0; b < bins; ++b) {
    double expected = 0.0;  // ∫ pdf over the bin, by the table's own density
    const int n = 2000;
    for (int j = 0; j < n; ++j) expected += visible_pdf::pdf(kLambdaMin + (b + (j + 0.5) / n) * kLambdaRange / bins);
    expected *= kLambdaRange / bins / n;
    EXPECT_NEAR(count[b] / draws, expected, 2e-5 + 1e-3 * expected) << "bin " << b;
  }
  double worst = 0.0;
  for (float l = kLambdaMin + 0.05f; l < kLambdaMax; l += 0.7f)
    worst = std::max(worst, std::fabs(visible_pdf::pdf(l) / visible_pdf::analyticPdf(l) - 1.0));
  EXPECT_LT(worst, 0.03);
  float d = 0.0f;
  const float l = visible_pdf::sample(0.3f, &d);
  EXPECT_FLOAT_EQ(d, visible_pdf::pdf(l));
}

// sampleVisible reads its N lanes from the rotated rows. Each must be the segment k₀ + i·K/N
// (mod K) at the draw's own place f in its segment, bit for bit, including draws whose lanes
// wrap past u = 1 and the segments at both ends of the range; and that is the draw u + i/N made
// one by one (visible_pdf::sample) but for the float rounding of u + i/N (0.01 nm).
template <int N>
void expectVisibleLanesAreSingleDraws() {
  std::vector<float> us = {0.0f, 0x1.fffffep-1f, 0.5f, 0.37f};
  if (N > 1) us.insert(us.end(), {1.0f / N, 1.0f - 1.0f / N});
  for (int j = 0; j < 4099; ++j) us.push_back((static_cast<float>(j) + 0.25f) / 4099.0f);
  const visible_pdf::Table& t = visible_pdf::table();
  for (float u : us) {
    const auto w = SampledWavelengths<N>::sampleVisible(u);
    int k0;
    float f;
    visible_pdf::locate(u, k0, f);
    for (int i = 0; i < N; ++i) {
      float d = 0.0f;
      const int k = (k0 + i * (visible_pdf::kKnots / N)) % visible_pdf::kKnots;
      const float l = visible_pdf::at(t.segment[static_cast<size_t>(k)], f, d);
      ASSERT_EQ(w.lambda[i], l) << "N " << N << " u " << u << " lane " << i;
      ASSERT_EQ(w.pdf[i], d) << "N " << N << " u " << u << " lane " << i;
      ASSERT_NEAR(w.lambda[i], visible_pdf::sample(SampledWavelengths<N>::rotated(u, i)), 0.01) << "N " << N << " u " << u;
    }
  }
}
TEST(Wavelengths, VisibleLanesAreTheRotatedDraws) {
  expectVisibleLanesAreSingleDraws<1>();
  expectVisibleLanesAreSingleDraws<4>();
  expectVisibleLanesAreSingleDraws<8>();
  expectVisibleLanesAreSingleDraws<16>();
}

// sampleUniform's lanes (four at a time with SSE) are kLambdaMin + rotated(u, i)·range to the
// bit, with the constant pdf, including draws whose lanes wrap past u = 1.
template <int N>
void expectUniformLanesAreTheRotatedDraws() {
  std::vector<float> us = {0.0f, 0x1.fffffep-1f, 0.5f, 1.0f / N, 1.0f - 1.0f / N};
  for (int j = 0; j < 4099; ++j) us.push_back((static_cast<float>(j) + 0.25f) / 4099.0f);
  for (float u : us) {
    const auto w = SampledWavelengths<N>::sampleUniform(u);
    for (int i = 0; i < N; ++i) {
      const float l = kLambdaMin + SampledWavelengths<N>::rotated(u, i) * kLambdaRange;
      ASSERT_EQ(w.lambda[i], l) << "N " << N << " u " << u << " lane " << i;
      ASSERT_EQ(w.pdf[i], 1.0f / kLambdaRange);
      ASSERT_GE(w.lambda[i], kLambdaMin);
      ASSERT_LE(w.lambda[i], kLambdaMax);  // u → 1 rounds to 830 nm itself
    }
  }
}
TEST(Wavelengths, UniformLanesAreTheRotatedDraws) {
  expectUniformLanesAreTheRotatedDraws<1>();
  expectUniformLanesAreTheRotatedDraws<4>();
  expectUniformLanesAreTheRotatedDraws<8>();
  expectUniformLanesAreTheRotatedDraws<16>();
}
