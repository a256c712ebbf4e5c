// The film: accumulates CIE XYZ per pixel from spectral samples, optionally radiance in
// spectral bins, and owns the conversion of what it holds to output images.
#pragma once
#include <Imath/ImathVec.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

#include "../color/colorimetry.h"
#include "../core/large_buffer.h"
#include "../core/sampled_spectrum.h"
#include "../core/spectrum.h"
#include "../core/wavelengths.h"
#include "image_buffer.h"

namespace spectral {

struct FilmOptions {
  int width = 0, height = 0;
  Observer observer = Observer::CIE1931_2deg;
  int spectralBins = 0;  // 0: none; else radiance in this many equal bins over 360–830 nm
  // Second moments per pixel, Σw² and Σw·x² of the samples' XYZ x, for their standard error
  // (spectral/render/path_pixel_error.h).
  bool moments = false;
};

// Colour matching functions tabulated at 1 nm for fast look-up while rendering, normalised by
// ∫ȳ so that radiance 1 at every wavelength gives Y = 1.
class CmfLookup {
 public:
  explicit CmfLookup(Observer o);
  // ∫ S(λ)·cmf(λ) dλ over 360–830 nm: what the film's estimate of a radiance L·S(λ) converges
  // to, per unit of L (trapezoid rule at 0.05 nm on the 1 nm tables).
  Imath::V3d integral(const Spectrum& s) const;
  // x̄, ȳ, z̄ / ∫ȳ at lambda (linear interpolation in the 1 nm table); 0 outside 360–830 nm.
  Imath::V3f operator()(float lambda) const {
    const float f = lambda - kLambdaMin;
    if (!(f >= 0.0f && f <= kLambdaRange)) return Imath::V3f(0.0f);  // also rejects NaN
    const int i = static_cast<int>(f);
    const float t = f - static_cast<float>(i);
    const float* a = &xyz_[8 * i];  // x̄, ȳ, z̄ at knot i, then the steps to knot i + 1
    return {a[0] + t * a[4], a[1] + t * a[5], a[2] + t * a[6]};
  }
  // Σ_i (*this)(lambda[i])·v[i] over n wavelengths, summed in order i (the film's sum per
  // sample): the same values and the same float operations as the loop over operator(). With
  // SSE, four wavelengths' knots and fractions are found together and a knot's x̄, ȳ, z̄ are
  // interpolated as one vector; a wavelength outside the table reads the table's zero record.
  Imath::V3f weightedSum(const float* lambda, const float* v, int n) const {
#if defined(__SSE2__)
    __m128 acc = _mm_setzero_ps();
    int k = 0;
    for (; k + 4 <= n; k += 4) {
      const __m128 f = _mm_sub_ps(_mm_loadu_ps(lambda + k), _mm_set1_ps(kLambdaMin));
      const __m128 in = _mm_and_ps(_mm_cmpge_ps(f, _mm_setzero_ps()), _mm_cmple_ps(f, _mm_set1_ps(kLambdaRange)));  // false for NaN
      const __m128i inside = _mm_castps_si128(in);
      const __m128i i = _mm_or_si128(_mm_and_si128(inside, _mm_cvttps_epi32(f)), _mm_andnot_si128(inside, _mm_set1_epi32(kZeroRecord)));
      const __m128 t = _mm_and_ps(in, _mm_sub_ps(f, _mm_cvtepi32_ps(i)));
      const __m128 w = _mm_loadu_ps(v + k);
      alignas(16) int knot[4];
      _mm_store_si128(reinterpret_cast<__m128i*>(knot), i);
      auto lane = [&](const float* a, __m128 tl, __m128 wl) {
        const __m128 c = _mm_add_ps(_mm_loadu_ps(a), _mm_mul_ps(tl, _mm_loadu_ps(a + 4)));
        acc = _mm_add_ps(acc, _mm_mul_ps(c, wl));
      };
      lane(&xyz_[8 * knot[0]], _mm_shuffle_ps(t, t, 0x00), _mm_shuffle_ps(w, w, 0x00));
      lane(&xyz_[8 * knot[1]], _mm_shuffle_ps(t, t, 0x55), _mm_shuffle_ps(w, w, 0x55));
      lane(&xyz_[8 * knot[2]], _mm_shuffle_ps(t, t, 0xAA), _mm_shuffle_ps(w, w, 0xAA));
      lane(&xyz_[8 * knot[3]], _mm_shuffle_ps(t, t, 0xFF), _mm_shuffle_ps(w, w, 0xFF));
    }
    alignas(16) float r[4];
    _mm_store_ps(r, acc);
    Imath::V3f sum(r[0], r[1], r[2]);
    for (; k < n; ++k) sum += (*this)(lambda[k]) * v[k];
    return sum;
#else
    Imath::V3f acc(0.0f);
    for (int k = 0; k < n; ++k) acc += (*this)(lambda[k]) * v[k];
    return acc;
#endif
  }

 private:
  static constexpr int kZeroRecord = static_cast<int>(kLambdaRange) + 1;  // after the 471 knots
  const float* xyz_;  // per nm from kLambdaMin: x̄, ȳ, z̄, 0 and their steps to the next nm (film.cpp); one table per observer shared by all
};

// Not synchronised: threads may add samples concurrently only to distinct pixels (e.g. one tile
// each), or each use their own Film and merge().
//
// Overflow saturates, it never becomes NaN: a sample's L(λ)/pdf(λ) beyond the float range (an
// intense light over a small pdf, or an infinite L) counts as ±FLT_MAX, so that its product with
// a CMF value of 0 is 0 instead of ∞·0; the sums are in double; and xyzImage() saturates at
// ±kMaxXyz, small enough that the colour matrices after it (working space, display, adaptation:
// rows of absolute sum below 64) stay finite in float. A NaN that L itself carries stays NaN.
inline constexpr float kMaxXyz = std::numeric_limits<float>::max() / 64.0f;

class Film {
 public:
  // Throws std::invalid_argument for a non-positive size or a negative bin count.
  explicit Film(const FilmOptions& o);

  int width() const { return opt_.width; }
  int height() const { return opt_.height; }
  const FilmOptions& options() const { return opt_; }

  // Adds one sample's estimate: XYZ += weight · (1/N) Σ_i L(λ_i)·cmf(λ_i)/pdf(λ_i), and the
  // weight to the pixel's weight sum. Wavelengths with pdf 0 (terminated) contribute nothing.
  template <int N>
  void addSample(int x, int y, const SampledSpectrum<N>& L, const SampledWavelengths<N>& w, float weight = 1.0f) {
    const size_t p = static_cast<size_t>(y) * opt_.width + x;
    // L/pdf per wavelength; terminated wavelengths (pdf 0) give 0 whatever L holds. (g++ 12 does
    // not vectorise this division once inlined: quotients() does it with SSE.)
    std::array<float, N> v;
    // A black sample (a miss, a shadow) adds exactly 0: no colour-matching look-ups.
    Imath::V3f xyz = quotients(L, w, v) ? cmf_.weightedSum(w.lambda.data(), v.data(), N) : Imath::V3f(0.0f);
    if (opt_.spectralBins > 0) {
      const float s = weight / N;
      for (int i = 0; i < N; ++i)
        if (v[i] != 0.0f) addToBin(p, w.lambda[i], s * v[i]);
    }
    xyz *= inverseCount<N>();
    addXyz(p, xyz, weight);
  }

  // One sample's contribution computed once, for adding it to several pixels with a filter
  // weight each (reconstruction filters that reach beyond the pixel):
  // addPrepared(x, y, prepare(L, w), weight) adds what addSample(x, y, L, w, weight) adds.
  template <int N>
  struct Prepared {
    Imath::V3f xyz{0.0f};  // (1/N) Σ_i L(λ_i)·cmf(λ_i)/pdf(λ_i)
    // λ_i and (1/N)·L(λ_i)/pdf(λ_i), for the bins: set by prepare() and read by addPrepared()
    // only when the film has bins (left unset otherwise: 2N stores a sample saved).
    std::array<float, N> lambda, value;
  };
  template <int N>
  Prepared<N> prepare(const SampledSpectrum<N>& L, const SampledWavelengths<N>& w) const {
    Prepared<N> s;
    std::array<float, N> v;
    if (quotients(L, w, v))  // else exactly 0 (a miss, a shadow): s.xyz stays 0
      s.xyz = cmf_.weightedSum(w.lambda.data(), v.data(), N) * inverseCount<N>();
    if (opt_.spectralBins > 0)  // what only the bins read
      for (int i = 0; i < N; ++i) {
        s.lambda[i] = w.lambda[i];
        s.value[i] = v[i] / N;
      }
    return s;
  }
  // Weights may be negative (filters with negative lobes); the pixel is then Σ weight·value /
  // Σ weight as always.
  template <int N>
  void addPrepared(int x, int y, const Prepared<N>& s, float weight) {
    const size_t p = static_cast<size_t>(y) * opt_.width + x;
    if (opt_.spectralBins > 0)
      for (int i = 0; i < N; ++i)
        if (s.value[i] != 0.0f) addToBin(p, s.lambda[i], weight * s.value[i]);
    addXyz(p, s.xyz, weight);
  }

  // Normalised XYZ of a pixel (sum / weight sum), Y = 1 for unit radiance.
  Imath::V3d pixelXyz(int x, int y) const;
  // Normalised mean radiance in bin b of a pixel (W·sr⁻¹·m⁻²·nm⁻¹ in scene units).
  double pixelBin(int x, int y, int b) const;
  float binCenter(int b) const;
  float binWidth() const;  // nm
  double weightSum(int x, int y) const { return weight_[static_cast<size_t>(y) * opt_.width + x]; }
  // A pixel's raw sums: Σw·x (XYZ), Σw, and with options().moments Σw² and Σw·x² (else 0).
  struct PixelSums {
    Imath::V3d xyz{0.0}, xyz2{0.0};
    double weight = 0.0, weight2 = 0.0;
  };
  PixelSums pixelSums(int x, int y) const;

  // The whole film as images: 3 channels X, Y, Z (normalised as pixelXyz), and spectralBins
  // channels of mean radiance. A pixel with weight sum 0 is 0, never NaN.
  ImageBuffer xyzImage() const;
  ImageBuffer binImage() const;

  // Adds another film's sums (same size and options; throws std::invalid_argument otherwise).
  void merge(const Film& other);
  // Adds the sums of `window`, a smaller film whose pixel (0, 0) is this film's (x0, y0) and which
  // lies inside it (same observer and bins; throws std::invalid_argument otherwise). The renderer
  // composes its tiles so (renderer.h, "Tiles").
  void addWindow(const Film& window, int x0, int y0);

  // The raw per-pixel sums, for moving a film between processes (spectral/mpi): per pixel, in
  // row order, X, Y, Z, the weight, then the bins. readSums takes what appendSums gave for a film
  // of the same size and options; throws std::invalid_argument for a size that does not match.
  size_t sumCount() const { return static_cast<size_t>(opt_.width) * opt_.height * sumsPerPixel(); }
  // X, Y, Z, weight; then Σw², Σw·X², Σw·Y², Σw·Z² with moments; then the bins.
  size_t sumsPerPixel() const { return sumsPerPixel(opt_); }
  static size_t sumsPerPixel(const FilmOptions& o) { return 4 + (o.moments ? 4 : 0) + static_cast<size_t>(o.spectralBins); }
  void appendSums(std::vector<double>& out) const;
  void readSums(const double* sums, size_t count);

 private:
  // L / pdf saturated (±∞ → ±FLT_MAX; NaN stays NaN), 0 where pdf = 0 (a terminated wavelength)
  // whatever L holds; written as selects so that it compiles without branches (N per sample).
  static float quotient(float L, float pdf) {
    constexpr float kMax = std::numeric_limits<float>::max();
    const bool live = pdf != 0.0f;
    float q = L / (live ? pdf : 1.0f);
    q = q > kMax ? kMax : q;
    q = q < -kMax ? -kMax : q;  // NaN passes both: a NaN in L stays NaN
    return live ? q : 0.0f;
  }
  // v[i] = quotient(L[i], w.pdf[i]), four at a time where SSE is there (the same IEEE
  // divisions and selects: the same bits); whether any v[i] is non-zero (or NaN).
  template <int N>
  static bool quotients(const SampledSpectrum<N>& L, const SampledWavelengths<N>& w, std::array<float, static_cast<size_t>(N)>& v) {
#if defined(__SSE2__)
    if constexpr (N % 4 == 0) {
      const __m128 hiMax = _mm_set1_ps(std::numeric_limits<float>::max()), loMax = _mm_set1_ps(-std::numeric_limits<float>::max());
      const __m128 one = _mm_set1_ps(1.0f), zero = _mm_setzero_ps();
      __m128 nonZero = zero;
      auto select = [](__m128 m, __m128 a, __m128 b) { return _mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b)); };
      for (int i = 0; i < N; i += 4) {
        const __m128 l = _mm_loadu_ps(&L.values()[static_cast<size_t>(i)]), pdf = _mm_loadu_ps(&w.pdf[static_cast<size_t>(i)]);
        const __m128 live = _mm_cmpneq_ps(pdf, zero);  // true for a NaN pdf, as pdf != 0 is
        __m128 q = _mm_div_ps(l, select(live, pdf, one));
        q = select(_mm_cmpgt_ps(q, hiMax), hiMax, q);  // NaN compares false: stays NaN
        q = select(_mm_cmplt_ps(q, loMax), loMax, q);
        q = _mm_and_ps(live, q);
        _mm_storeu_ps(&v[static_cast<size_t>(i)], q);
        nonZero = _mm_or_ps(nonZero, _mm_cmpneq_ps(q, zero));  // true for NaN too
      }
      return _mm_movemask_ps(nonZero) != 0;
    }
#endif
    bool any = false;
    for (int i = 0; i < N; ++i) any |= (v[i] = quotient(L[i], w.pdf[i])) != 0.0f;  // NaN: != 0
    return any;
  }
  // What the 1/N average multiplies by: for N a power of two 1/N is exact and the product is
  // the quotient x/N to the bit, without three divisions.
  template <int N>
  static float inverseCount() {
    static_assert((N & (N - 1)) == 0, "N must be a power of two for 1/N to be exact");
    return 1.0f / static_cast<float>(N);
  }
  void addToBin(size_t p, float lambda, float value);
  // x: a sample's (1/N)·Σ L·cmf/pdf, before its weight.
  void addXyz(size_t p, const Imath::V3f& x, float weight) {
    const Imath::V3f wx = x * weight;
    xyz_[p] += Imath::V3d(wx.x, wx.y, wx.z);
    weight_[p] += weight;
    if (opt_.moments) {
      const double w = weight;
      weight2_[p] += w * w;
      xyz2_[p] += w * Imath::V3d(double(x.x) * x.x, double(x.y) * x.y, double(x.z) * x.z);
    }
  }

  FilmOptions opt_;
  CmfLookup cmf_;
  // Per-pixel sums, in huge pages where the kernel has them (core/large_buffer.h).
  LargeVector<Imath::V3d> xyz_;
  LargeVector<double> weight_;
  LargeVector<double> weight2_;   // Σw² per pixel (moments only)
  LargeVector<Imath::V3d> xyz2_;  // Σw·x² per pixel (moments only)
  LargeVector<double> bins_;      // spectralBins per pixel
};

}  // namespace spectral
