// The film: unbiased XYZ and spectral-bin estimates from hero-wavelength samples.
#include "spectral/io/film.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "spectral/color/colorimetry.h"
#include "spectral/core/spectrum.h"

using namespace spectral;

namespace {
float uniform01(std::mt19937& rng) { return static_cast<float>(rng() >> 8) * (1.0f / 16777216.0f); }

// Mean and standard deviation of the per-sample estimates, to set tolerances from the sample count.
struct Stats {
  double sum = 0, sum2 = 0;
  long n = 0;
  void add(double v) { sum += v, sum2 += v * v, ++n; }
  double mean() const { return sum / n; }
  double stderrOfMean() const {
    const double m = mean();
    return std::sqrt(std::max(0.0, sum2 / n - m * m) / (n - 1));
  }
};

// Feeds S samples of spectrum s to a 1×1 film with N wavelengths and records the spread of the
// per-sample XYZ estimates (1/N)·Σ cmf(λ_i)·L(λ_i)/p(λ_i): the film's own sum is what is compared,
// the spread only sets the tolerance.
template <int N>
void sampleInto(Film& film, const Spectrum& s, WavelengthSampling mode, int S, std::array<Stats, 3>& st) {
  std::mt19937 rng(1234 + N);
  const CmfLookup lut(film.options().observer);
  for (int k = 0; k < S; ++k) {
    const auto w = SampledWavelengths<N>::make(mode, uniform01(rng));
    const auto L = s.sample(w);
    film.addSample(0, 0, L, w);
    Imath::V3d v(0.0);
    for (int i = 0; i < N; ++i)
      if (w.pdf[i] > 0) v += Imath::V3d(lut(w.lambda[i])) * (L[i] / w.pdf[i] / N);
    for (int a = 0; a < 3; ++a) st[a].add(v[a]);
  }
}

// The exact expectation of the film's estimator for spectrum s: ∫ s·cmf dλ / ∫ȳ, by the
// midpoint rule at 0.01 nm over 360–830 nm (the integrand is piecewise smooth between 1 nm knots;
// the midpoint rule's error at h = 0.01 nm is below 1e-8 relative).
Imath::V3d exactXyz(const Spectrum& s, Observer o) {
  Imath::V3d r(0.0);
  const int n = 47000;
  const double h = kLambdaRange / n;
  for (int i = 0; i < n; ++i) {
    const double l = kLambdaMin + (i + 0.5) * h;
    const double v = s(static_cast<float>(l));
    for (int a = 0; a < 3; ++a) r[a] += v * cmf(o, a)(static_cast<float>(l)) * h;
  }
  return r / cmfYIntegral(o);
}

template <int N>
void checkConstantConverges(WavelengthSampling mode) {
  const Spectrum one = Spectrum::constant(1.0f);
  const int S = 1 << 17;
  Film film(FilmOptions{1, 1});
  std::array<Stats, 3> st;
  sampleInto<N>(film, one, mode, S, st);
  const Imath::V3d ref = emissionToXyz(one);
  EXPECT_NEAR(ref.y, 1.0, 1e-12);  // normalisation: radiance 1 gives Y = 1
  const Imath::V3d got = film.pixelXyz(0, 0);
  for (int a = 0; a < 3; ++a) {
    // 5 standard errors of the mean of S = 2^17 samples (the chance of a false failure is 6e-7),
    // plus the difference between the film's exact integral of the piecewise-linear CMFs and
    // emissionToXyz's 5 nm summation: 2.5 nm · (cmf(360) + cmf(830)) / ∫ȳ.
    const double rule = 2.5 * (cmf(Observer::CIE1931_2deg, a)(360.0f) + cmf(Observer::CIE1931_2deg, a)(830.0f)) /
                        cmfYIntegral(Observer::CIE1931_2deg);
    const double tol = 5.0 * st[a].stderrOfMean() + rule + 1e-6;
    EXPECT_NEAR(got[a], ref[a], tol) << "N=" << N << " axis " << a << " stderr " << st[a].stderrOfMean();
    // The tolerance is meaningful: below 1.5 % (the worst case, N = 4 uniform, has a per-sample
    // standard deviation of ~1 in X and Z, so 5/sqrt(2^17) ≈ 1.4 %).
    EXPECT_LT(tol, 0.015 * ref[a]);
  }
}
}  // namespace

TEST(Film, ConstantRadianceConvergesToEmissionToXyz) {
  for (auto mode : {WavelengthSampling::Uniform, WavelengthSampling::Visible}) {
    checkConstantConverges<4>(mode);
    checkConstantConverges<8>(mode);
    checkConstantConverges<16>(mode);
  }
}

TEST(Film, ImportanceSampledSpectraAreUnbiased) {
  // A spectrum with structure (D65, tabulated at 5 nm) and a smooth one (blackbody 3200 K),
  // sampled with the visible pdf: the film's mean converges to the exact integral.
  const Spectrum d65 = illuminant("D65").scaled(0.01f);
  const Spectrum bb = Spectrum::blackbody(3200.0f).scaled(1e-6f);
  for (const Spectrum* s : {&d65, &bb}) {
    const int S = 1 << 15;
    Film film(FilmOptions{1, 1});
    std::array<Stats, 3> st;
    sampleInto<8>(film, *s, WavelengthSampling::Visible, S, st);
    const Imath::V3d ref = exactXyz(*s, Observer::CIE1931_2deg), got = film.pixelXyz(0, 0);
    for (int a = 0; a < 3; ++a)  // 5 standard errors (see above) + float accumulation 1e-6 relative
      EXPECT_NEAR(got[a], ref[a], 5.0 * st[a].stderrOfMean() + 1e-6 * ref[a]) << s->describe() << " axis " << a;
  }
}

TEST(Film, EvenWavelengthsOfAConstantGiveTheRiemannSum) {
  // Deterministic mode: with S samples the N·S wavelengths are a midpoint grid, so the film holds
  // the midpoint-rule integral of the CMFs; for 8·64 = 512 points this is within 1e-4 of exact.
  Film film(FilmOptions{1, 1});
  const int S = 64;
  for (int s = 0; s < S; ++s) {
    const auto w = SampledWavelengths<8>::even((s + 0.5f) / S);
    film.addSample(0, 0, SampledSpectrum<8>(1.0f), w);
  }
  const Imath::V3d ref = exactXyz(Spectrum::constant(1.0f), Observer::CIE1931_2deg), got = film.pixelXyz(0, 0);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(got[a], ref[a], 1e-4);
}

TEST(Film, TerminatedWavelengthsStayUnbiased) {
  // After terminateSecondary only the hero wavelength carries the estimate, with pdf/N.
  const int S = 1 << 15;
  Film film(FilmOptions{1, 1});
  Stats st;
  std::mt19937 rng(7);
  const CmfLookup lut(Observer::CIE1931_2deg);
  for (int k = 0; k < S; ++k) {
    auto w = SampledWavelengths<4>::sampleUniform(uniform01(rng));
    w.terminateSecondary();
    film.addSample(0, 0, SampledSpectrum<4>(1.0f), w);
    st.add(lut(w.lambda[0]).y / w.pdf[0] / 4);  // the one surviving term of the estimate
  }
  EXPECT_NEAR(film.pixelXyz(0, 0).y, 1.0, 5.0 * st.stderrOfMean() + 1e-5);
}

TEST(Film, WeightsNormaliseAndZeroWeightIsZero) {
  Film film(FilmOptions{2, 1});
  const auto w = SampledWavelengths<4>::even(0.5f);
  film.addSample(0, 0, SampledSpectrum<4>(1.0f), w, 0.25f);
  film.addSample(0, 0, SampledSpectrum<4>(3.0f), w, 0.75f);
  const Film single = [&] {
    Film f(FilmOptions{1, 1});
    f.addSample(0, 0, SampledSpectrum<4>(2.5f), w);
    return f;
  }();
  // 0.25·1 + 0.75·3 = 2.5, as one sample of 2.5.
  EXPECT_NEAR(film.pixelXyz(0, 0).y, single.pixelXyz(0, 0).y, 1e-6);
  EXPECT_DOUBLE_EQ(film.weightSum(0, 0), 1.0);
  // Pixel (1, 0) received nothing: 0, not NaN.
  const Imath::V3d z = film.pixelXyz(1, 0);
  EXPECT_EQ(z.x, 0.0);
  EXPECT_EQ(z.y, 0.0);
  EXPECT_EQ(z.z, 0.0);
  const ImageBuffer img = film.xyzImage();
  for (float v : img.data) EXPECT_TRUE(std::isfinite(v));
}

TEST(Film, SpectralBinsOfAConstantAreTheConstant) {
  // 47 bins of 10 nm; 8 even wavelengths × 47 samples = 376 = 8 per bin, so each bin holds the
  // exact mean (up to float rounding, 1e-5 relative).
  FilmOptions o{1, 1};
  o.spectralBins = 47;
  Film film(o);
  EXPECT_FLOAT_EQ(film.binWidth(), 10.0f);
  EXPECT_FLOAT_EQ(film.binCenter(0), 365.0f);
  EXPECT_FLOAT_EQ(film.binCenter(46), 825.0f);
  const int S = 47;
  for (int s = 0; s < S; ++s) film.addSample(0, 0, SampledSpectrum<8>(2.0f), SampledWavelengths<8>::even((s + 0.5f) / S));
  for (int b = 0; b < 47; ++b) EXPECT_NEAR(film.pixelBin(0, 0, b), 2.0, 2e-5) << b;
}

TEST(Film, SpectralBinsAreUnbiasedMeans) {
  // A ramp 0..1 over the range, sampled at random with the visible pdf: each bin converges to the
  // ramp's mean over the bin, i.e. its value at the bin centre.
  FilmOptions o{1, 1};
  o.spectralBins = 10;
  Film film(o);
  const Spectrum ramp = Spectrum::table({kLambdaMin, kLambdaMax}, {0.0f, 1.0f});
  std::mt19937 rng(99);
  const int S = 1 << 15;
  std::vector<Stats> st(10);
  for (int k = 0; k < S; ++k) {
    const auto w = SampledWavelengths<8>::sampleVisible(uniform01(rng));
    const auto L = ramp.sample(w);
    film.addSample(0, 0, L, w);
    std::array<double, 10> est{};  // this sample's estimate of each bin mean: Σ L/p / (N·Δ)
    for (int i = 0; i < 8; ++i) est[std::min(9, static_cast<int>((w.lambda[i] - kLambdaMin) / 47.0f))] += L[i] / w.pdf[i] / (8 * 47.0);
    for (int b = 0; b < 10; ++b) st[b].add(est[b]);
  }
  for (int b = 0; b < 10; ++b) {
    const double expected = (film.binCenter(b) - kLambdaMin) / kLambdaRange;
    EXPECT_NEAR(film.pixelBin(0, 0, b), expected, 5.0 * st[b].stderrOfMean() + 1e-6) << b;  // 5 standard errors
  }
}

TEST(Film, CmfLookupMatchesTheTable) {
  for (auto obs : {Observer::CIE1931_2deg, Observer::CIE1964_10deg}) {
    const CmfLookup lut(obs);
    const double norm = cmfYIntegral(obs);
    for (float l : {360.0f, 455.0f, 555.0f, 599.0f, 700.0f, 830.0f}) {
      const Imath::V3f v = lut(l);
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(v[a], cmf(obs, a)(l) / norm, 1e-7) << l;  // float storage
    }
    // Between the 1 nm knots the CIE 5 nm table is linear too, so the look-up is exact there.
    const Imath::V3f mid = lut(556.3f);
    EXPECT_NEAR(mid.y, cmf(obs, 1)(556.3f) / norm, 1e-6);
    EXPECT_EQ(lut(359.9f).y, 0.0f);
    EXPECT_EQ(lut(830.1f).y, 0.0f);
    EXPECT_EQ(lut(std::nanf("")).y, 0.0f);
  }
}

TEST(Film, MergeAddsSums) {
  Film a(FilmOptions{1, 1}), b(FilmOptions{1, 1});
  const auto w = SampledWavelengths<4>::even(0.5f);
  a.addSample(0, 0, SampledSpectrum<4>(1.0f), w);
  b.addSample(0, 0, SampledSpectrum<4>(3.0f), w);
  a.merge(b);
  EXPECT_DOUBLE_EQ(a.weightSum(0, 0), 2.0);
  Film c(FilmOptions{1, 1});
  c.addSample(0, 0, SampledSpectrum<4>(2.0f), w);
  EXPECT_NEAR(a.pixelXyz(0, 0).y, c.pixelXyz(0, 0).y, 1e-6);
  EXPECT_THROW(a.merge(Film(FilmOptions{2, 1})), std::invalid_argument);
}

TEST(Film, BadSizesAreErrors) {
  EXPECT_THROW(Film(FilmOptions{0, 10}), std::invalid_argument);
  FilmOptions o{4, 4};
  o.spectralBins = -1;
  EXPECT_THROW(Film{o}, std::invalid_argument);
}

// CmfLookup::weightedSum is the loop Σ cmf(λ_i)·v_i over operator(), bit for bit: at knots,
// between them, at both ends, outside the range and at NaN (0 there, as operator() gives, so
// that FLT_MAX counts 0 but a NaN value stays NaN).
TEST(Film, CmfWeightedSumIsTheLoopOverLookUps) {
  const CmfLookup cmf(Observer::CIE1931_2deg);
  const float lambda[] = {360.0f, 360.5f, 455.25f, 555.0f, 600.731f, 829.99f, 830.0f, 830.5f, 300.0f, NAN, 512.0f};
  const float value[] = {1.0f, 2.5f, -0.75f, 3.0f, 1e-3f, 7.0f, 2.0f, std::numeric_limits<float>::max(), 5.0f, 1.0f, 0.5f};
  for (int count = 1; count <= 9; ++count) {  // the first 9 entries (the last two: below)
    Imath::V3f loop(0.0f);
    for (int i = 0; i < count; ++i) loop += cmf(lambda[i]) * value[i];
    const Imath::V3f sum = cmf.weightedSum(lambda, value, count);
    EXPECT_EQ(sum.x, loop.x) << count;
    EXPECT_EQ(sum.y, loop.y) << count;
    EXPECT_EQ(sum.z, loop.z) << count;
  }
  const float nanValue[] = {1.0f, NAN};
  EXPECT_TRUE(std::isnan(cmf.weightedSum(lambda + 3, nanValue, 2).y));
  // NaN wavelengths contribute 0, like outside the range.
  const Imath::V3f withNan = cmf.weightedSum(lambda + 9, value + 9, 2);
  EXPECT_EQ(withNan.y, cmf(512.0f).y * 0.5f);
}

// The film's L / pdf per wavelength (Film::quotients, SSE for N = 4, 8, 16): the rule of
// film.h bit for bit — saturated at ±FLT_MAX, NaN kept, 0 where pdf = 0 whatever L holds.
template <int N>
void checkQuotients() {
  constexpr float kMax = std::numeric_limits<float>::max();
  const float Ls[] = {1.0f, -2.5f, 3e38f, -3e38f, INFINITY, -INFINITY, NAN, 0.0f, -0.0f, 7.25f, 1e-30f, 5.0f, 2.0f, NAN, 1.0f, 4.0f};
  const float ps[] = {0.5f, 0.25f, 1e-3f, 1e-3f, 0.1f, 0.1f, 0.2f, 0.0f, 3.0f, 0.0f, 1e-10f, NAN, 0.0f, 0.0f, 3.0f, 0.125f};
  FilmOptions o;
  o.width = o.height = 1;
  o.spectralBins = 4;
  const Film film(o);
  for (int shift = 0; shift < 16; shift += N > 1 ? 1 : 3) {
    SampledSpectrum<N> L;
    SampledWavelengths<N> w;
    for (int i = 0; i < N; ++i) {
      L[i] = Ls[(i + shift) % 16];
      w.pdf[static_cast<size_t>(i)] = ps[(i + shift) % 16];
      w.lambda[static_cast<size_t>(i)] = 400.0f + 10.0f * static_cast<float>(i);
    }
    const auto prep = film.prepare(L, w);
    for (int i = 0; i < N; ++i) {
      const float pdf = w.pdf[static_cast<size_t>(i)];
      float q = pdf != 0.0f ? L[i] / pdf : 0.0f;
      if (pdf != 0.0f) q = q > kMax ? kMax : (q < -kMax ? -kMax : q);
      const float got = prep.value[static_cast<size_t>(i)] * static_cast<float>(N);
      if (std::isnan(q)) EXPECT_TRUE(std::isnan(got)) << N << " " << i;
      else EXPECT_EQ(std::bit_cast<std::uint32_t>(got), std::bit_cast<std::uint32_t>(q)) << N << " " << i << " " << got << " " << q;
    }
  }
}
TEST(Film, QuotientsSaturateKeepNanAndDropTerminated) {
  checkQuotients<1>();
  checkQuotients<4>();
  checkQuotients<8>();
  checkQuotients<16>();
}

// A black sample (every L/pdf zero: a miss, a shadow, or only terminated wavelengths) skips the
// colour-matching look-ups: it must still add exactly 0 and its weight, while one non-zero (or
// NaN) wavelength in any lane, of either SSE half, is summed as before.
template <int N>
void checkBlackSamples() {
  FilmOptions o;
  o.width = o.height = 1;
  const CmfLookup cmf(o.observer);
  SampledWavelengths<N> w;
  for (int i = 0; i < N; ++i) {
    w.lambda[static_cast<size_t>(i)] = 380.0f + 25.0f * static_cast<float>(i);
    w.pdf[static_cast<size_t>(i)] = 1.0f / 470.0f;
  }
  {
    Film film(o);
    SampledSpectrum<N> L(0.0f);
    L[0] = 5.0f;  // only terminated wavelengths carry radiance
    SampledWavelengths<N> dead = w;
    dead.pdf[0] = 0.0f;
    film.addSample(0, 0, L, dead, 2.0f);
    film.addPrepared(0, 0, film.prepare(SampledSpectrum<N>(0.0f), w), 3.0f);
    EXPECT_EQ(film.weightSum(0, 0), 5.0);
    EXPECT_EQ(film.pixelXyz(0, 0), Imath::V3d(0.0)) << N;
  }
  for (int lane = 0; lane < N; ++lane) {
    SampledSpectrum<N> L(0.0f);
    L[lane] = 2.0f;
    const Imath::V3f expect = cmf(w.lambda[static_cast<size_t>(lane)]) * (2.0f / w.pdf[static_cast<size_t>(lane)]) / static_cast<float>(N);
    const auto prep = Film(o).prepare(L, w);
    EXPECT_FLOAT_EQ(prep.xyz.y, expect.y) << N << " lane " << lane;
    EXPECT_GT(prep.xyz.y, 0.0f) << N << " lane " << lane;
    L[lane] = NAN;
    EXPECT_TRUE(std::isnan(Film(o).prepare(L, w).xyz.y)) << N << " lane " << lane;
  }
}
TEST(Film, BlackSamplesAddZeroAndLoneWavelengthsCount) {
  checkBlackSamples<1>();
  checkBlackSamples<4>();
  checkBlackSamples<8>();
  checkBlackSamples<16>();
}
