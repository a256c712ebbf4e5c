// A continuous spectrum over wavelength (nm): the value scenes, materials and lights hold.
// Evaluated pointwise, or at a set of sampled wavelengths.
#pragma once
#include <algorithm>
#include <memory>
#include <string>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "sampled_spectrum.h"
#include "wavelengths.h"

namespace spectral {

// Piecewise-linear table over wavelength. Outside its range it either holds the end values
// (measured reflectances) or is zero (tabulated emission, CIE tables defined on a sub-range).
struct SpectrumTable {
  std::vector<float> lambda;  // strictly increasing, nm
  std::vector<float> value;
  bool zeroOutside = false;
  // > 0 when the knots are evenly spaced, lambda[i] = lambda[0] + i·step to 1e-5 of the step
  // (the CIE tables, measured spectra at 5 or 10 nm): eval then finds the segment by division
  // instead of a search. Set by Spectrum::table.
  float step = 0.0f;
  float eval(float l) const;
  // The even spacing of these knots, or 0 when they are not evenly spaced (or fewer than 3).
  static float evenStep(const std::vector<float>& lambda);
};

// Coefficients of the sigmoid-polynomial model of Jakob & Hanika 2019:
// s(λ) = S(c0·λ² + c1·λ + c2), S(x) = 1/2 + x / (2·sqrt(1 + x²)), λ in nm.
struct SigmoidPolynomial {
  float c0 = 0.0f, c1 = 0.0f, c2 = 0.0f;
  float eval(float lambda) const;
};

class Spectrum {
 public:
  enum class Kind { Constant, Table, Blackbody, Sigmoid };

  Spectrum() = default;  // constant 0
  static Spectrum constant(float c);
  static Spectrum table(std::vector<float> lambda, std::vector<float> value, bool zeroOutside = false);
  static Spectrum table(std::shared_ptr<const SpectrumTable> t);
  // Planck's law, spectral radiance in W·sr⁻¹·m⁻²·nm⁻¹ at temperature T (K).
  static Spectrum blackbody(float kelvin);
  // scale · S(poly(λ)) · (illuminant(λ) if given): the RGB lift's three variants build on this.
  static Spectrum sigmoid(SigmoidPolynomial p, float scale = 1.0f,
                          std::shared_ptr<const SpectrumTable> illuminant = nullptr);

  Kind kind() const { return kind_; }
  float scale() const { return scale_; }
  Spectrum scaled(float s) const {
    Spectrum r = *this;
    r.scale_ *= s;
    return r;
  }
  bool isConstant() const { return kind_ == Kind::Constant; }
  bool isZero() const { return kind_ == Kind::Constant && (constant_ == 0.0f || scale_ == 0.0f); }
  float constantValue() const { return constant_ * scale_; }
  float temperature() const { return temperature_; }
  const SigmoidPolynomial& polynomial() const { return poly_; }
  const SpectrumTable* tableData() const { return table_.get(); }
  // True when both are the same function by construction (same kind, parameters, scale and
  // shared table): a material whose k_a is its k_d evaluates it once.
  bool sameAs(const Spectrum& o) const {
    return kind_ == o.kind_ && scale_ == o.scale_ && constant_ == o.constant_ && temperature_ == o.temperature_ &&
           poly_.c0 == o.poly_.c0 && poly_.c1 == o.poly_.c1 && poly_.c2 == o.poly_.c2 && table_ == o.table_;
  }
  // The evaluation grid's step in nm (see grid_), 0 when evaluated otherwise.
  float gridStep() const { return grid_ ? 1.0f / grid_->invStep : 0.0f; }

  float operator()(float lambda) const { return scale_ * evalUnscaled(lambda); }

  template <int N>
  SampledSpectrum<N> sample(const SampledWavelengths<N>& w) const {
    if (kind_ == Kind::Constant) return SampledSpectrum<N>(constant_ * scale_);
#if defined(__SSE2__)
    // Four at a time, computed in registers: the scalar loop's stores, read back as vectors by
    // the first operation on the result, stalled store forwarding (perf, bench_render).
    if constexpr (N % 4 == 0) {
      if (grid_) {
        SampledSpectrum<N> r;
        for (int i = 0; i < N; i += 4)
          if (!gridAt4(&w.lambda[static_cast<size_t>(i)], &r[i])) evalGrid(&w.lambda[static_cast<size_t>(i)], &r[i], 4);
        return r;
      }
    }
#endif
    std::array<float, N> v;
    if (grid_) evalGrid(w.lambda.data(), v.data(), N);  // inline: every light and reflectance of a shading point
    else evalMany(w.lambda.data(), v.data(), N);
    return SampledSpectrum<N>(v);
  }
  // out[i] = (*this)(lambda[i]) for i < n: the kind dispatched once for all n.
  void evalMany(const float* lambda, float* out, int n) const;

  // Largest value over the visible range (sampled at 1 nm, and at table knots).
  float maxValue() const;
  // Human-readable summary for `info` and error messages.
  std::string describe() const;

  // The values at kLambdaMin + i·step over the visible range, evaluated there by linear
  // interpolation (exact outside it), so that a sample costs two loads per wavelength:
  //  - Blackbody: Planck's law every kPlanckStep. Relative error ≈ h²/8·|B''/B|: 1.1e-5 at
  //    1000 K, 3.5e-7 at 3200 K, 6e-8 at 6500 K (5e-5 at 500 K), plus float rounding
  //    (tests/core/spectrum_test.cpp checks it), far under a half float's 5e-4; it spares a
  //    per-sample exp and pow in the renderer's hot path.
  //  - Table: when every knot inside the visible range lies on a grid of 1, 0.5 or 0.1 nm
  //    (and a table that is zero outside its range covers the visible range), the table
  //    resampled on that grid: the same piecewise-linear function (to float rounding), found
  //    without a search. Other tables are evaluated at their knots.
  struct Grid {
    float invStep = 0.0f;
    std::vector<float> v;  // at kLambdaMin + i / invStep, i = 0 … v.size() − 1 (the last at kLambdaMax)
  };
  // The grid's linear interpolation at lambda, which must lie in the visible range.
  static float gridAt(const Grid& g, float lambda) {
    const float x = (lambda - kLambdaMin) * g.invStep;
    const size_t i = std::min(static_cast<size_t>(x), g.v.size() - 2);
    const float t = x - static_cast<float>(i);
    return g.v[i] + t * (g.v[i + 1] - g.v[i]);
  }
  static bool visible(float lambda) { return lambda >= kLambdaMin && lambda <= kLambdaMax; }  // false for NaN

 private:
  float evalUnscaled(float lambda) const;
#if defined(__SSE2__)
  // out[0..3] = (*this)(lambda[0..3]) by the grid, with gridAt's operations in the same order (so
  // the same bits), when all four lie in the visible range; false, with nothing written, if not.
  bool gridAt4(const float* lambda, float* out) const {
    const Grid& g = *grid_;
    const __m128 l = _mm_loadu_ps(lambda);
    const __m128 inside = _mm_and_ps(_mm_cmpge_ps(l, _mm_set1_ps(kLambdaMin)), _mm_cmple_ps(l, _mm_set1_ps(kLambdaMax)));
    if (_mm_movemask_ps(inside) != 0xF) return false;  // NaN compares false
    const __m128 x = _mm_mul_ps(_mm_sub_ps(l, _mm_set1_ps(kLambdaMin)), _mm_set1_ps(g.invStep));
    __m128i k = _mm_cvttps_epi32(x);  // x ≥ 0: truncation as static_cast<size_t>
    const __m128i last = _mm_set1_epi32(static_cast<int>(g.v.size()) - 2);
    const __m128i over = _mm_cmpgt_epi32(k, last);
    k = _mm_or_si128(_mm_and_si128(over, last), _mm_andnot_si128(over, k));
    const __m128 t = _mm_sub_ps(x, _mm_cvtepi32_ps(k));
    const float* v = g.v.data();
    const int k0 = _mm_cvtsi128_si32(k), k1 = _mm_cvtsi128_si32(_mm_shuffle_epi32(k, 1)),
              k2 = _mm_cvtsi128_si32(_mm_shuffle_epi32(k, 2)), k3 = _mm_cvtsi128_si32(_mm_shuffle_epi32(k, 3));
    const __m128 a = _mm_setr_ps(v[k0], v[k1], v[k2], v[k3]), b = _mm_setr_ps(v[k0 + 1], v[k1 + 1], v[k2 + 1], v[k3 + 1]);
    _mm_storeu_ps(out, _mm_mul_ps(_mm_set1_ps(scale_), _mm_add_ps(a, _mm_mul_ps(t, _mm_sub_ps(b, a)))));
    return true;
  }
#endif
  // evalMany for a spectrum with a grid.
  void evalGrid(const float* lambda, float* out, int n) const {
    for (int i = 0; i < n; ++i) out[i] = scale_ * (visible(lambda[i]) ? gridAt(*grid_, lambda[i]) : evalUnscaled(lambda[i]));
  }

  Kind kind_ = Kind::Constant;
  float scale_ = 1.0f;
  float constant_ = 0.0f;
  float temperature_ = 0.0f;
  SigmoidPolynomial poly_;
  std::shared_ptr<const SpectrumTable> table_;  // Table kind, or the illuminant of a Sigmoid
  std::shared_ptr<const Grid> grid_;  // see Grid
};

inline constexpr float kPlanckStep = 0.1f;  // nm

// Planck's law B(λ, T) in W·sr⁻¹·m⁻²·nm⁻¹ (CODATA 2018 constants).
double planck(double lambdaNm, double kelvin);

}  // namespace spectral
