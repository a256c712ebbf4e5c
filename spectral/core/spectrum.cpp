#include "spectrum.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace spectral {

float SpectrumTable::eval(float l) const {
  if (lambda.empty()) return 0.0f;
  if (l <= lambda.front()) return (zeroOutside && l < lambda.front()) ? 0.0f : value.front();
  if (l >= lambda.back()) return (zeroOutside && l > lambda.back()) ? 0.0f : value.back();
  size_t i;  // the knot above l
  if (step > 0.0f) {
    const float x = (l - lambda.front()) / step, last = static_cast<float>(lambda.size() - 1);
    i = x >= 0.0f && x < last ? static_cast<size_t>(x) + 1 : x >= last ? lambda.size() - 1 : 1;  // NaN: 1
    // Rounding may land one segment off at a knot: step back or on (the value there is the same).
    if (l < lambda[i - 1]) --i;
    else if (l >= lambda[i] && i + 1 < lambda.size()) ++i;
  } else {
    i = static_cast<size_t>(std::upper_bound(lambda.begin(), lambda.end(), l) - lambda.begin());
  }
  const float t = (l - lambda[i - 1]) / (lambda[i] - lambda[i - 1]);
  return value[i - 1] + t * (value[i] - value[i - 1]);
}

float SigmoidPolynomial::eval(float lambda) const {
  const float x = std::fma(std::fma(c0, lambda, c1), lambda, c2);
  if (std::isinf(x)) return x > 0 ? 1.0f : 0.0f;
  // 1/2 + x/(2r), r = sqrt(1 + x²), written without cancellation: S = 1/(2r(r − x)) for x < 0
  // keeps full relative precision for dark values (the direct form loses it below ~1e-4), and
  // 1 − 1/(2r(r + x)) for x ≥ 0 reaches 1 when x² overflows.
  const float r = std::sqrt(std::fma(x, x, 1.0f));
  if (x < 0.0f) return 1.0f / (2.0f * r * (r - x));
  return 1.0f - 1.0f / (2.0f * r * (r + x));
}

double planck(double lambdaNm, double kelvin) {
  if (kelvin <= 0.0) return 0.0;
  constexpr double h = 6.62607015e-34, c = 299792458.0, kb = 1.380649e-23;
  const double l = lambdaNm * 1e-9;
  const double b = (2.0 * h * c * c) / (std::pow(l, 5) * (std::expm1((h * c) / (l * kb * kelvin))));
  return b * 1e-9;  // per metre → per nanometre
}

Spectrum Spectrum::constant(float c) {
  Spectrum s;
  s.kind_ = Kind::Constant;
  s.constant_ = c;
  return s;
}

Spectrum Spectrum::table(std::vector<float> lambda, std::vector<float> value, bool zeroOutside) {
  if (lambda.size() != value.size() || lambda.empty())
    throw std::invalid_argument("spectrum table needs as many values as wavelengths, at least one");
  for (size_t i = 1; i < lambda.size(); ++i)
    if (!(lambda[i] > lambda[i - 1]))
      throw std::invalid_argument(fmt::format(
          "spectrum table wavelengths must increase strictly ({} nm follows {} nm)", lambda[i], lambda[i - 1]));
  for (size_t i = 0; i < value.size(); ++i)
    if (!std::isfinite(value[i]) || !std::isfinite(lambda[i]))
      throw std::invalid_argument(fmt::format("spectrum table entry {} is not a finite number", i));
  auto t = std::make_shared<SpectrumTable>();
  t->lambda = std::move(lambda);
  t->value = std::move(value);
  t->zeroOutside = zeroOutside;
  return table(std::move(t));
}

float SpectrumTable::evenStep(const std::vector<float>& lambda) {
  if (lambda.size() < 3) return 0.0f;
  const double step = (static_cast<double>(lambda.back()) - lambda.front()) / static_cast<double>(lambda.size() - 1);
  for (size_t i = 0; i < lambda.size(); ++i)
    if (std::fabs(lambda[i] - (lambda.front() + static_cast<double>(i) * step)) > 1e-5 * step) return 0.0f;
  return static_cast<float>(step);
}

namespace {
// The table, or a copy that knows its even spacing (SpectrumTable::step).
std::shared_ptr<const SpectrumTable> withEvenStep(std::shared_ptr<const SpectrumTable> t) {
  if (!t || t->step != 0.0f) return t;
  const float step = SpectrumTable::evenStep(t->lambda);
  if (step == 0.0f) return t;
  auto even = std::make_shared<SpectrumTable>(*t);
  even->step = step;
  return even;
}
}  // namespace

namespace {

// f at kLambdaMin + i·step over the visible range (the last knot at kLambdaMax), the wavelength
// in double (a float's rounding of it would show in a steep Planck curve).
template <class F>
std::shared_ptr<const Spectrum::Grid> sampledGrid(double step, F f) {
  const int n = static_cast<int>(std::lround(kLambdaRange / step)) + 1;
  auto g = std::make_shared<Spectrum::Grid>();
  g->invStep = static_cast<float>(1.0 / step);
  g->v.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) g->v[static_cast<size_t>(i)] = f(kLambdaMin + i * step);
  return g;
}

// The grid a table's piecewise-linear function is exactly (to float rounding) on: the coarsest
// of 1, 0.5 and 0.1 nm that holds every knot inside the visible range; none when no such grid
// exists, or when the table drops to zero inside the visible range (the step at its end would
// become a ramp).
std::shared_ptr<const Spectrum::Grid> tableGrid(const SpectrumTable& t) {
  if (t.lambda.empty()) return nullptr;
  if (t.zeroOutside && (t.lambda.front() > kLambdaMin || t.lambda.back() < kLambdaMax)) return nullptr;
  for (const double step : {1.0, 0.5, 0.1}) {
    bool onGrid = true;
    for (float l : t.lambda) {
      if (l < kLambdaMin || l > kLambdaMax) continue;
      // On the grid to a float's rounding of the knot (its ulp is 6e-5 nm at 830 nm).
      const double r = (static_cast<double>(l) - kLambdaMin) / step;
      if (std::fabs(r - std::round(r)) * step > 1e-4) {
        onGrid = false;
        break;
      }
    }
    if (onGrid) return sampledGrid(step, [&](double l) { return t.eval(static_cast<float>(l)); });
  }
  return nullptr;
}

}  // namespace

Spectrum Spectrum::table(std::shared_ptr<const SpectrumTable> t) {
  Spectrum s;
  s.kind_ = Kind::Table;
  s.table_ = withEvenStep(std::move(t));
  if (s.table_) s.grid_ = tableGrid(*s.table_);
  return s;
}

Spectrum Spectrum::blackbody(float kelvin) {
  if (!(kelvin > 0.0f) || !std::isfinite(kelvin))
    throw std::invalid_argument(fmt::format("blackbody temperature must be a positive number of kelvin, not {}", kelvin));
  Spectrum s;
  s.kind_ = Kind::Blackbody;
  s.temperature_ = kelvin;
  s.grid_ = sampledGrid(kPlanckStep, [&](double l) { return static_cast<float>(planck(l, kelvin)); });
  return s;
}

Spectrum Spectrum::sigmoid(SigmoidPolynomial p, float scale, std::shared_ptr<const SpectrumTable> illuminant) {
  Spectrum s;
  s.kind_ = Kind::Sigmoid;
  s.poly_ = p;
  s.scale_ = scale;
  s.table_ = withEvenStep(std::move(illuminant));
  return s;
}

float Spectrum::evalUnscaled(float lambda) const {
  if (grid_ && visible(lambda)) return gridAt(*grid_, lambda);
  switch (kind_) {
    case Kind::Constant: return constant_;
    case Kind::Table: return table_->eval(lambda);
    case Kind::Blackbody: return static_cast<float>(planck(lambda, temperature_));
    case Kind::Sigmoid: {
      const float v = poly_.eval(lambda);
      return table_ ? v * table_->eval(lambda) : v;
    }
  }
  return 0.0f;
}

void Spectrum::evalMany(const float* lambda, float* out, int n) const {
  if (grid_) {
    evalGrid(lambda, out, n);
    return;
  }
  switch (kind_) {
    case Kind::Constant:
      for (int i = 0; i < n; ++i) out[i] = constant_ * scale_;
      return;
    case Kind::Table:
    case Kind::Blackbody:
      for (int i = 0; i < n; ++i) out[i] = scale_ * evalUnscaled(lambda[i]);
      return;
    case Kind::Sigmoid:
      for (int i = 0; i < n; ++i) out[i] = poly_.eval(lambda[i]);
      if (table_)
        for (int i = 0; i < n; ++i) out[i] *= table_->eval(lambda[i]);
      for (int i = 0; i < n; ++i) out[i] *= scale_;
      return;
  }
}

float Spectrum::maxValue() const {
  if (kind_ == Kind::Constant) return constantValue();
  float m = -INFINITY;
  for (int l = static_cast<int>(kLambdaMin); l <= static_cast<int>(kLambdaMax); ++l)
    m = std::max(m, (*this)(static_cast<float>(l)));
  if (table_)
    for (float l : table_->lambda)
      if (l >= kLambdaMin && l <= kLambdaMax) m = std::max(m, (*this)(l));
  return m;
}

std::string Spectrum::describe() const {
  switch (kind_) {
    case Kind::Constant: return fmt::format("constant {}", constantValue());
    case Kind::Table:
      return fmt::format("table of {} samples {}–{} nm ×{}", table_->lambda.size(), table_->lambda.front(),
                         table_->lambda.back(), scale_);
    case Kind::Blackbody: return fmt::format("blackbody {} K ×{}", temperature_, scale_);
    case Kind::Sigmoid:
      return fmt::format("sigmoid polynomial ({}, {}, {}) ×{}{}", poly_.c0, poly_.c1, poly_.c2, scale_,
                         table_ ? " × illuminant" : "");
  }
  return "?";
}

}  // namespace spectral
