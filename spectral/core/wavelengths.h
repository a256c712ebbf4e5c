// The sampled wavelengths that travel with every radiance value.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace spectral {

// The visible range the whole toolkit integrates over.
inline constexpr float kLambdaMin = 360.0f;
inline constexpr float kLambdaMax = 830.0f;
inline constexpr float kLambdaRange = kLambdaMax - kLambdaMin;

// The wavelength counts the renderer is compiled for: kSupportedWavelengthCounts, wavelength_counts.h.

// Importance density over the visible range: p(λ) ∝ 1/cosh²(B·(λ − 538 nm)), the form proposed by
// Radziszewski, Boryczko and Alda (2009) for sampling where the CIE observer is sensitive, here
// normalised over exactly [kLambdaMin, kLambdaMax]. The renderer samples it through a table: its
// inverse CDF at kKnots + 1 points, linear between them, so that a sample costs no
// transcendental function (atanh, cosh) and its density — piecewise constant, 1/(kKnots·Δλ_k)
// on segment k — is exactly that of the samples drawn (unbiased whatever the table's fit).
namespace visible_pdf {
inline constexpr double kB = 0.0072;
inline constexpr double kCenter = 538.0;
inline constexpr int kKnots = 1024;
inline double tanhLo() { return std::tanh(kB * (kLambdaMin - kCenter)); }
inline double tanhHi() { return std::tanh(kB * (kLambdaMax - kCenter)); }
// The analytic density and its inverse CDF (what the table is built from).
inline double analyticPdf(double lambda) {
  if (lambda < kLambdaMin || lambda > kLambdaMax) return 0.0;
  const double a = kB / (tanhHi() - tanhLo());
  const double c = std::cosh(kB * (lambda - kCenter));
  return a / (c * c);
}
inline double analyticSample(double u) {
  const double lo = tanhLo(), hi = tanhHi();
  const double l = kCenter + std::atanh(lo + (hi - lo) * u) / kB;
  return std::fmin(std::fmax(l, static_cast<double>(kLambdaMin)), static_cast<double>(kLambdaMax));
}
struct Table {
  std::array<float, kKnots + 1> lambda{};  // the inverse CDF at u = k/kKnots
  // Segment k, [lambda[k], lambda[k+1]), as one 16-byte record: one cache line per draw.
  struct Segment {
    float lambda, width, pdf, unused;  // lambda[k], lambda[k+1] − lambda[k], the density on it
  };
  std::array<Segment, kKnots> segment{};
};
inline const Table& table() {
  static const Table t = [] {
    Table r;
    for (int k = 0; k <= kKnots; ++k) r.lambda[k] = static_cast<float>(analyticSample(static_cast<double>(k) / kKnots));
    r.lambda[0] = kLambdaMin;
    r.lambda[kKnots] = kLambdaMax;
    for (int k = 0; k < kKnots; ++k)
      r.segment[k] = {r.lambda[k], r.lambda[k + 1] - r.lambda[k], 1.0f / (kKnots * (r.lambda[k + 1] - r.lambda[k])), 0.0f};
    return r;
  }();
  return t;
}
// u in [0, 1) as its segment k and its place f in [0, 1) inside it. No branch (draws with u spread
// over [0, 1) would mispredict it).
inline void locate(float u, int& k, float& f) {
  const float x = u * kKnots;  // exact: a power-of-two scaling
  const int i = static_cast<int>(x);
  k = i < kKnots - 1 ? i : kKnots - 1;
  f = x - static_cast<float>(k);
}
// λ at place f of segment s, and its density in density.
inline float at(const Table::Segment& s, float f, float& density) {
  density = s.pdf;
  const float l = s.lambda + f * s.width;
  return l < kLambdaMax ? l : kLambdaMax;
}
// λ for u in [0, 1) from table t, and its density in density.
inline float sampleFrom(const Table& t, float u, float& density) {
  int k;
  float f;
  locate(u, k, f);
  return at(t.segment[static_cast<size_t>(k)], f, density);
}
// The segments of N rotated draws u + i/N in lane order, for SampledWavelengths<N>::sampleVisible:
// a draw in segment k₀ = r + q·kKnots/N (r < kKnots/N) has its N lanes in segments
// r + ((q + i) mod N)·kKnots/N, which row r holds at entries q … q + N − 1 (each row twice over,
// so that no lane wraps): the N lanes are read as consecutive floats, not gathered one by one.
template <int N>
struct RotatedSegments {
  static_assert(kKnots % N == 0, "the rotated draws must land on the table's segments alike");
  static constexpr int kRows = kKnots / N;
  struct Row {
    alignas(16) std::array<float, 2 * N> lambda, width, pdf;
  };
  std::array<Row, kRows> row;
};
template <int N>
const RotatedSegments<N>& rotatedSegments() {
  static const RotatedSegments<N> t = [] {
    RotatedSegments<N> r;
    const Table& s = table();
    for (int k = 0; k < RotatedSegments<N>::kRows; ++k) {
      auto& row = r.row[static_cast<size_t>(k)];
      for (int j = 0; j < 2 * N; ++j) {
        const Table::Segment& g = s.segment[static_cast<size_t>(k + (j % N) * RotatedSegments<N>::kRows)];
        row.lambda[static_cast<size_t>(j)] = g.lambda;
        row.width[static_cast<size_t>(j)] = g.width;
        row.pdf[static_cast<size_t>(j)] = g.pdf;
      }
    }
    return r;
  }();
  return t;
}
inline float sample(float u, float* density = nullptr) {
  float d;
  const float l = sampleFrom(table(), u, d);
  if (density) *density = d;
  return l;
}
// The density of the samples at λ (the segment's).
inline float pdf(float lambda) {
  if (lambda < kLambdaMin || lambda > kLambdaMax) return 0.0f;
  const Table& t = table();
  const auto it = std::upper_bound(t.lambda.begin(), t.lambda.end(), lambda);
  const int k = std::clamp(static_cast<int>(it - t.lambda.begin()) - 1, 0, kKnots - 1);
  return t.segment[static_cast<size_t>(k)].pdf;
}
}  // namespace visible_pdf

enum class WavelengthSampling {
  Uniform,   // hero wavelength, uniform density
  Visible,   // hero wavelength, importance-sampled by visible_pdf
  Even,      // deterministic, evenly spaced (reference renders)
};

template <int N>
struct SampledWavelengths {
  std::array<float, N> lambda{};
  std::array<float, N> pdf{};

  static constexpr int size() { return N; }

  // The i-th rotated draw, u + i/N wrapped into [0, 1) without a branch.
  static float rotated(float u, int i) {
    const float ui = u + static_cast<float>(i) / N;
    return ui - static_cast<float>(ui >= 1.0f);
  }
  // Hero-wavelength stratification: one draw u in [0,1); wavelength i sits at u + i/N (mod 1)
  // in the sampling domain, so the N values are evenly rotated through the range.
  static SampledWavelengths sampleUniform(float u) {
    SampledWavelengths w;
#if defined(__SSE2__)
    // Four lanes at a time with rotated()'s operations (the same bits), stored as vectors: the
    // film reads them as vectors, and scalar stores stalled its loads (store forwarding).
    if constexpr (N % 4 == 0) {
      const __m128 uv = _mm_set1_ps(u), one = _mm_set1_ps(1.0f);
      for (int i = 0; i < N; i += 4) {
        const __m128 step = _mm_div_ps(_mm_setr_ps(static_cast<float>(i), static_cast<float>(i + 1), static_cast<float>(i + 2),
                                                   static_cast<float>(i + 3)),
                                       _mm_set1_ps(static_cast<float>(N)));
        const __m128 ui = _mm_add_ps(uv, step);
        const __m128 r = _mm_sub_ps(ui, _mm_and_ps(_mm_cmpge_ps(ui, one), one));
        _mm_storeu_ps(&w.lambda[static_cast<size_t>(i)], _mm_add_ps(_mm_set1_ps(kLambdaMin), _mm_mul_ps(r, _mm_set1_ps(kLambdaRange))));
        _mm_storeu_ps(&w.pdf[static_cast<size_t>(i)], _mm_set1_ps(1.0f / kLambdaRange));
      }
      return w;
    }
#endif
    for (int i = 0; i < N; ++i) {
      w.lambda[i] = kLambdaMin + rotated(u, i) * kLambdaRange;
      w.pdf[i] = 1.0f / kLambdaRange;
    }
    return w;
  }
  // The N rotated draws u + i/N fall at the same place x − k₀ inside their table segments
  // (kKnots is a multiple of N): the segment index is found once, and the N segments are
  // consecutive entries of a row of visible_pdf::rotatedSegments. Each lane is
  // visible_pdf::sample(rotated(u, i)) to the bit (wavelengths_test.cpp).
  static SampledWavelengths sampleVisible(float u) {
    using Rows = visible_pdf::RotatedSegments<N>;
    SampledWavelengths w;
    int k0;
    float f;
    visible_pdf::locate(u, k0, f);
    const typename Rows::Row& row = visible_pdf::rotatedSegments<N>().row[static_cast<size_t>(k0 % Rows::kRows)];
    const size_t q = static_cast<size_t>(k0 / Rows::kRows);
#if defined(__SSE2__)
    if constexpr (N % 4 == 0) {
      const __m128 fv = _mm_set1_ps(f), top = _mm_set1_ps(kLambdaMax);
      for (size_t i = 0; i < N; i += 4) {
        const __m128 l = _mm_add_ps(_mm_loadu_ps(&row.lambda[q + i]), _mm_mul_ps(fv, _mm_loadu_ps(&row.width[q + i])));
        _mm_storeu_ps(&w.lambda[i], _mm_min_ps(l, top));  // l < max ? l : max, as visible_pdf::at
        _mm_storeu_ps(&w.pdf[i], _mm_loadu_ps(&row.pdf[q + i]));
      }
      return w;
    }
#endif
    for (size_t i = 0; i < N; ++i) {
      const float l = row.lambda[q + i] + f * row.width[q + i];
      w.lambda[i] = l < kLambdaMax ? l : kLambdaMax;
      w.pdf[i] = row.pdf[q + i];
    }
    return w;
  }
  // Deterministic evenly spaced set: with offset = (s + 0.5)/S over S samples per pixel, all N·S
  // wavelengths of a pixel form one regular midpoint grid over the visible range.
  static SampledWavelengths even(float offset) { return sampleUniform(offset / N); }

  static SampledWavelengths make(WavelengthSampling mode, float u) {
    switch (mode) {
      case WavelengthSampling::Visible: return sampleVisible(u);
      case WavelengthSampling::Even: return even(u);
      case WavelengthSampling::Uniform: break;
    }
    return sampleUniform(u);
  }

  // Keeps only the hero wavelength (for paths that split by wavelength, e.g. dispersion); its
  // pdf is divided by N so the film's 1/N average stays unbiased.
  void terminateSecondary() {
    if (secondaryTerminated()) return;
    for (int i = 1; i < N; ++i) pdf[i] = 0.0f;
    pdf[0] /= N;
  }
  bool secondaryTerminated() const {
    for (int i = 1; i < N; ++i)
      if (pdf[i] != 0.0f) return false;
    return true;
  }
};

}  // namespace spectral
