#include "spectral/render/pixel_strata.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace spectral;

namespace {
// The cell of width 1/(S·N) that u lies in, after undoing the shift ρ.
long cellOf(float u, float shift, int cells) {
  double v = static_cast<double>(u) - static_cast<double>(shift);
  if (v < 0.0) v += 1.0;
  return std::lround(std::floor(v * cells));
}
}  // namespace

// heroDraw: the N rotated lanes u_s + i/N of a pixel's S samples take each of the S·N cells of
// width 1/(S·N) exactly once, whatever ξ_s, for S below, equal to and above N, coprime with N
// or not; and the heroes one per stratum of width 1/S. (With u_s = (s + ξ_s)/S, the draw before
// it, at S = 16 and N = 8 each stratum of width 1/16 held 8 lanes jittered independently: 128
// wavelengths stratified as 16.)
TEST(PixelStrata, HeroDrawsStratifyAllWavelengthsOfAPixel) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (int n : {1, 4, 8, 16})
    for (int spp : {2, 3, 4, 5, 6, 8, 12, 16, 24, 33, 64, 100}) {
      const float shift = uni(rng);
      const int cells = spp * n;
      std::vector<int> lanes(static_cast<size_t>(cells), 0), heroes(static_cast<size_t>(spp), 0);
      for (int s = 0; s < spp; ++s) {
        const float u = heroDraw(s, spp, n, uni(rng), shift);
        ASSERT_GE(u, 0.0f);
        ASSERT_LT(u, 1.0f);
        double v = static_cast<double>(u) - shift;
        if (v < 0.0) v += 1.0;
        ++heroes[static_cast<size_t>(std::floor(v * spp))];
        for (int i = 0; i < n; ++i) {
          float ui = u + static_cast<float>(i) / static_cast<float>(n);  // as the lanes are rotated
          if (ui >= 1.0f) ui -= 1.0f;
          ++lanes[static_cast<size_t>(cellOf(ui, shift, cells) % cells)];
        }
      }
      for (int c = 0; c < cells; ++c) ASSERT_EQ(lanes[static_cast<size_t>(c)], 1) << "S " << spp << " N " << n << " cell " << c;
      for (int s = 0; s < spp; ++s) ASSERT_EQ(heroes[static_cast<size_t>(s)], 1) << "S " << spp << " N " << n << " stratum " << s;
    }
}

// Each hero by itself is uniform on [0, 1) over the pixels' shifts ρ (what a path that follows
// the hero alone needs): a chi-square test of 20 bins over 40 000 pixels for sample 3 of 16, at
// N = 8, below the 99.9 % point of χ²(19), 43.8.
TEST(PixelStrata, EachHeroIsUniformOverThePixels) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  constexpr int kBins = 20, kPixels = 40000;
  std::vector<int> bins(kBins, 0);
  for (int p = 0; p < kPixels; ++p) {
    const float u = heroDraw(3, 16, 8, uni(rng), uni(rng));
    ++bins[static_cast<size_t>(std::min(static_cast<int>(u * kBins), kBins - 1))];
  }
  const double expected = static_cast<double>(kPixels) / kBins;
  double chi2 = 0.0;
  for (int b : bins) chi2 += (b - expected) * (b - expected) / expected;
  EXPECT_LT(chi2, 43.8);
  // Without the shift the hero of sample 3 stays in its cell, c = 8·3 + ⌊3·8/16⌋ = 25 of 128:
  // the shift is what spreads it (the test can fail).
  for (int p = 0; p < 1000; ++p) {
    const float u = heroDraw(3, 16, 8, uni(rng), 0.0f);
    ASSERT_GE(u, 25.0f / 128.0f);
    ASSERT_LT(u, 26.0f / 128.0f);
  }
}

// One sample per pixel draws u = ξ unchanged (the renderer's 1-spp images keep their bits).
TEST(PixelStrata, OneSampleDrawsXiItself) {
  for (float xi : {0.0f, 0.25f, 0.5f, 0.999f}) EXPECT_EQ(heroDraw(0, 1, 8, xi, 0.7f), xi);
}
