// The path tracer against closed forms of the furnace (spectral/render/path_integrator.h):
// a closed enclosure whose walls all have the reflectance ρ(λ) and emit the radiance L_e(λ) has
//   L(λ) = L_e(λ)·Σ_k ρ(λ)^k = L_e(λ)/(1 − ρ(λ))
// everywhere, and with paths of at most D bounces the truncated sum L_e·(1 − ρ^(D+1))/(1 − ρ).
// Each render is compared through the film's colour (CIE XYZ, what the film converges to is
// ∫ L(λ)·cmf(λ) dλ) with the standard error the renderer reports (path_pixel_error.h).
//
// Tolerances: the image mean of Y against the closed form within 3 of its standard errors
// √(Σ σ_p²)/P (a pixel's samples are independent of every other pixel's, so the pixel errors
// add in quadrature); at most 5 % of the pixels outside 3 σ of their own (expected 0.27 % for
// a normal estimate; 5 % leaves room for the skewed distribution of a path estimate at a few
// dozen samples).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "path_test_util.h"

using namespace spectral;
using namespace spectral::test;

namespace {

int pixelsOutside(const PathRender& r, double expected, int c, double k) {
  int n = 0;
  for (int y = 0; y < r.film.height(); ++y)
    for (int x = 0; x < r.film.width(); ++x) {
      const double v = r.film.pixelXyz(x, y)[c];
      if (std::fabs(v - expected) > k * r.errors->standardError(x, y)[c]) ++n;
    }
  return n;
}

void expectAgrees(const PathRender& r, const Imath::V3d& expected) {
  const int P = r.film.width() * r.film.height();
  for (int c = 0; c < 3; ++c) {
    const PooledMean m = pooled(r, c);
    ASSERT_GT(m.sigma, 0.0) << "channel " << c;
    EXPECT_NEAR(m.mean, expected[c], 3.0 * m.sigma) << "channel " << c << ": σ = " << m.sigma;
    EXPECT_LE(pixelsOutside(r, expected[c], c, 3.0), P / 20) << "channel " << c;
  }
}

}  // namespace

TEST(PathFurnace, SpectralEnclosureIsEmissionOverOneMinusReflectance) {
  const Spectrum rho = Spectrum::table({360, 450, 550, 650, 830}, {0.3f, 0.8f, 0.5f, 0.7f, 0.4f});
  const Spectrum Le = Spectrum::table({360, 500, 600, 830}, {0.2f, 1.0f, 0.6f, 0.9f});
  const Scene s = furnace(rho, Le, 8, 8, 200);  // ρ^201 < 1e-19: no truncation to speak of
  const PathRender r = renderWithErrors(s, 64, 11);
  const Imath::V3d expected = expectedXyz([&](float l) { return Le(l) / (1.0 - rho(l)); });
  expectAgrees(r, expected);
}

TEST(PathFurnace, MaxDepthTruncatesTheGeometricSeries) {
  // D = 2: L = L_e·(1 + ρ + ρ²) exactly, the bias max_depth introduces (path_integrator.h).
  const float rho = 0.6f;
  const Scene s = furnace(Spectrum::constant(rho), Spectrum::constant(1.0f), 8, 8, 2);
  const PathRender r = renderWithErrors(s, 64, 3);
  const double L = 1.0 + rho + rho * rho;
  expectAgrees(r, expectedXyz([&](float) { return L; }));
  // And the untruncated value 1/(1 − ρ) = 2.5 is far outside: the test can tell them apart.
  EXPECT_GT(std::fabs(pooled(r, 1).mean - expectedXyz([&](float) { return 1.0 / (1.0 - rho); }).y), 20.0 * pooled(r, 1).sigma);
}

TEST(PathFurnace, WhiteFurnaceConverges) {
  // ρ = 1 − ε, ε = 0.02: L = 50·L_e; paths of a mean 50 bounces, Russian roulette keeps them
  // finite. With max_depth 256 the truncated series is L_e·(1 − ρ^257)/ε (0.56 % below 50·L_e).
  const double eps = 0.02;
  const Scene s = furnace(Spectrum::constant(static_cast<float>(1.0 - eps)), Spectrum::constant(1.0f), 8, 8, 256);
  const PathRender r = renderWithErrors(s, 64, 5);
  const double L = (1.0 - std::pow(1.0 - eps, 257)) / eps;
  expectAgrees(r, expectedXyz([&](float) { return L; }));
  for (int y = 0; y < r.film.height(); ++y)
    for (int x = 0; x < r.film.width(); ++x) ASSERT_TRUE(std::isfinite(r.film.pixelXyz(x, y).y));
}

TEST(PathFurnace, ReportedStandardErrorMatchesTheSpreadOfSeeds) {
  // K independent seeds: per pixel the variance of Y across the seeds against the mean of the
  // reported σ², pooled over the pixels. With 8 seeds × 64 pixels the pooled spread has
  // 448 degrees of freedom (relative standard deviation √(2/448) = 6.7 % for normal values);
  // the ratio must lie within [0.7, 1.4] (about 5 of those standard deviations).
  const Scene s = furnace(Spectrum::constant(0.6f), Spectrum::constant(1.0f), 8, 8, 200);
  constexpr int K = 8;
  std::vector<PathRender> runs;
  for (int k = 0; k < K; ++k) runs.push_back(renderWithErrors(s, 16, 100 + static_cast<std::uint64_t>(k)));
  double spread = 0.0, reported = 0.0;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      double m = 0.0;
      for (const auto& r : runs) m += r.film.pixelXyz(x, y).y / K;
      double v = 0.0, s2 = 0.0;
      for (const auto& r : runs) {
        const double d = r.film.pixelXyz(x, y).y - m;
        v += d * d / (K - 1);
        s2 += std::pow(r.errors->standardError(x, y).y, 2) / K;
      }
      spread += v;
      reported += s2;
    }
  ASSERT_GT(reported, 0.0);
  const double ratio = spread / reported;
  EXPECT_GT(ratio, 0.7);
  EXPECT_LT(ratio, 1.4);
}

TEST(PathFurnace, SameSeedSameImageWhateverTheThreads) {
  const Scene s = furnace(Spectrum::constant(0.5f), Spectrum::constant(1.0f), 8, 8, 50);
  const PathRender a = renderWithErrors(s, 4, 9, 8, 1), b = renderWithErrors(s, 4, 9, 8, 2), c = renderWithErrors(s, 4, 10, 8, 1);
  bool differs = false;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      EXPECT_EQ(a.film.pixelXyz(x, y), b.film.pixelXyz(x, y));
      EXPECT_EQ(a.errors->standardError(x, y), b.errors->standardError(x, y));
      differs |= a.film.pixelXyz(x, y) != c.film.pixelXyz(x, y);
    }
  EXPECT_TRUE(differs) << "another seed must give another image";
}
