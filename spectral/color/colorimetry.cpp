// Spectra to CIE XYZ, chromaticity, CIELAB, luminance and correlated colour temperature.
#include "../core/text.h"
#include "colorimetry.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "cie_tables.h"

namespace spectral {

namespace {

// The CMF knots every integral here sums over: 360, 365, …, 830 nm (95 knots), built once per
// observer from the embedded CIE table.
constexpr int kKnots = 95;
constexpr double kFirstNm = 360.0, kStepNm = 5.0;

struct ObserverKnots {
  std::array<double, kKnots> x{}, y{}, z{};
  double ySum = 0.0;                 // Σ ȳ_k (the 5 nm factor cancels in ratios)
  std::array<Spectrum, 3> spectra;  // x̄, ȳ, z̄ as piecewise-linear spectra
};

const ObserverKnots& knots(Observer o) {
  static const std::array<ObserverKnots, 2> all = [] {
    std::array<ObserverKnots, 2> k;
    for (int i = 0; i < 2; ++i) {
      const cie::ObserverTable& t = cie::kObserverTables[i];
      if (t.firstNm != kFirstNm || t.stepNm != kStepNm || t.count != kKnots)
        throw std::logic_error("embedded CIE observer table is not 360–830 nm at 5 nm");
      std::vector<float> lambda(kKnots);
      std::array<std::vector<float>, 3> v;
      for (auto& a : v) a.resize(kKnots);
      for (int j = 0; j < kKnots; ++j) {
        k[i].x[j] = t.x[j];
        k[i].y[j] = t.y[j];
        k[i].z[j] = t.z[j];
        k[i].ySum += t.y[j];
        lambda[j] = static_cast<float>(kFirstNm + kStepNm * j);
        v[0][j] = static_cast<float>(t.x[j]);
        v[1][j] = static_cast<float>(t.y[j]);
        v[2][j] = static_cast<float>(t.z[j]);
      }
      for (int a = 0; a < 3; ++a) k[i].spectra[a] = Spectrum::table(lambda, v[a], /*zeroOutside=*/true);
    }
    return k;
  }();
  return all[o == Observer::CIE1931_2deg ? 0 : 1];
}

inline double knotNm(int k) { return kFirstNm + kStepNm * k; }

// Σ_k s(λ_k)·(x̄, ȳ, z̄)_k, unnormalised.
Imath::V3d sumProduct(const Spectrum& s, const ObserverKnots& ok) {
  Imath::V3d r(0.0);
  for (int k = 0; k < kKnots; ++k) {
    const double v = s(static_cast<float>(knotNm(k)));
    r.x += v * ok.x[k];
    r.y += v * ok.y[k];
    r.z += v * ok.z[k];
  }
  return r;
}

Imath::V3d planckXyz(double kelvin) {
  const ObserverKnots& ok = knots(Observer::CIE1931_2deg);
  Imath::V3d r(0.0);
  for (int k = 0; k < kKnots; ++k) {
    const double v = planck(knotNm(k), kelvin);
    r.x += v * ok.x[k];
    r.y += v * ok.y[k];
    r.z += v * ok.z[k];
  }
  return r;
}

}  // namespace

Observer parseObserver(std::string_view s) {
  const std::string l = lower(s);
  if (l == "1931" || l == "2" || l == "cie1931" || l == "2deg") return Observer::CIE1931_2deg;
  if (l == "1964" || l == "10" || l == "cie1964" || l == "10deg") return Observer::CIE1964_10deg;
  throw std::invalid_argument(
      fmt::format("unknown observer '{}' (expected 1931 for the CIE 1931 2° observer or 1964 for the "
                  "CIE 1964 10° observer)",
                  s));
}

const char* observerName(Observer o) {
  return o == Observer::CIE1931_2deg ? "CIE 1931 2°" : "CIE 1964 10°";
}

const Spectrum& cmf(Observer o, int axis) {
  if (axis < 0 || axis > 2) throw std::invalid_argument(fmt::format("CMF axis must be 0, 1 or 2, not {}", axis));
  return knots(o).spectra[static_cast<size_t>(axis)];
}

double cmfYIntegral(Observer o) { return knots(o).ySum * kStepNm; }

Imath::V3d emissionToXyz(const Spectrum& s, Observer o) {
  const ObserverKnots& ok = knots(o);
  return sumProduct(s, ok) / ok.ySum;
}

Imath::V3d reflectanceToXyz(const Spectrum& reflectance, const Spectrum& illuminant, Observer o) {
  const ObserverKnots& ok = knots(o);
  Imath::V3d r(0.0);
  double ySum = 0.0;
  for (int k = 0; k < kKnots; ++k) {
    const float l = static_cast<float>(knotNm(k));
    const double e = illuminant(l);
    const double v = e * reflectance(l);
    r.x += v * ok.x[k];
    r.y += v * ok.y[k];
    r.z += v * ok.z[k];
    ySum += e * ok.y[k];
  }
  if (!(ySum > 0.0) || !std::isfinite(ySum))
    throw std::invalid_argument(
        fmt::format("the illuminant ({}) has no luminance over 360–830 nm", illuminant.describe()));
  return r * (100.0 / ySum);
}

Imath::V3d whiteXyz(const Spectrum& illuminant, Observer o) {
  const Imath::V3d w = sumProduct(illuminant, knots(o));
  if (!(w.y > 0.0) || !std::isfinite(w.y))
    throw std::invalid_argument(
        fmt::format("the illuminant ({}) has no luminance over 360–830 nm", illuminant.describe()));
  return w / w.y;
}

double luminance(const Spectrum& s) {
  // V(λ) is ȳ of the CIE 1931 observer, whichever observer the colour is computed for.
  return kMaxLuminousEfficacy * sumProduct(s, knots(Observer::CIE1931_2deg)).y * kStepNm;
}

Chromaticity xyOf(const Imath::V3d& xyz) {
  const double s = xyz.x + xyz.y + xyz.z;
  if (s == 0.0) return {0.0, 0.0};
  return {xyz.x / s, xyz.y / s};
}

Imath::V3d xyYToXyz(Chromaticity c, double Y) {
  if (c.y == 0.0) return Imath::V3d(0.0);
  return {c.x * Y / c.y, Y, (1.0 - c.x - c.y) * Y / c.y};
}

Chromaticity uvOf(const Imath::V3d& xyz) {
  const double d = xyz.x + 15.0 * xyz.y + 3.0 * xyz.z;
  if (d == 0.0) return {0.0, 0.0};
  return {4.0 * xyz.x / d, 6.0 * xyz.y / d};
}

Imath::V3d xyzToLab(const Imath::V3d& xyz, const Imath::V3d& white) {
  if (!(white.x > 0.0 && white.y > 0.0 && white.z > 0.0))
    throw std::invalid_argument("CIELAB needs a white with positive X, Y and Z");
  // f(t) = t^(1/3) above (6/29)³, else the linear segment t/(3·(6/29)²) + 4/29 that meets it
  // with the same value and slope (CIE 015:2004 §8.2.1: 841/108·t + 16/116).
  constexpr double d = 6.0 / 29.0;
  const auto f = [](double t) { return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0; };
  const double fx = f(xyz.x / white.x), fy = f(xyz.y / white.y), fz = f(xyz.z / white.z);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

CorrelatedColorTemperature correlatedColorTemperature(const Imath::V3d& xyz) {
  CorrelatedColorTemperature r;
  const double d = xyz.x + 15.0 * xyz.y + 3.0 * xyz.z;
  if (!(d > 0.0) || !std::isfinite(d)) return r;
  const Chromaticity uv = uvOf(xyz);

  // The Planckian locus in uv, tabulated once per mired from 10 to 1000 µrd (100000–1000 K).
  constexpr int kMiredLo = 10, kMiredHi = 1000;
  static const std::vector<Chromaticity> locus = [] {
    std::vector<Chromaticity> l;
    for (int m = kMiredLo; m <= kMiredHi; ++m) l.push_back(uvOf(planckXyz(1e6 / m)));
    return l;
  }();
  const auto dist2 = [&](Chromaticity p) { return (p.x - uv.x) * (p.x - uv.x) + (p.y - uv.y) * (p.y - uv.y); };
  size_t best = 0;
  for (size_t i = 1; i < locus.size(); ++i)
    if (dist2(locus[i]) < dist2(locus[best])) best = i;
  const bool atEnd = best == 0 || best + 1 == locus.size();

  // Golden-section refinement in mired around the best knot (the distance is unimodal there).
  double lo = kMiredLo + std::max<double>(0.0, static_cast<double>(best) - 1.0);
  double hi = kMiredLo + std::min<double>(static_cast<double>(locus.size() - 1), static_cast<double>(best) + 1.0);
  const auto at = [&](double mired) { return dist2(uvOf(planckXyz(1e6 / mired))); };
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  double fa = at(a), fb = at(b);
  for (int it = 0; it < 60 && hi - lo > 1e-9; ++it) {
    if (fa < fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - g * (hi - lo);
      fa = at(a);
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + g * (hi - lo);
      fb = at(b);
    }
  }
  const double mired = 0.5 * (lo + hi);
  const Chromaticity p = uvOf(planckXyz(1e6 / mired));
  r.kelvin = 1e6 / mired;
  r.duv = std::sqrt(dist2(p)) * (uv.y >= p.y ? 1.0 : -1.0);
  r.valid = !atEnd && std::abs(r.duv) <= 0.05;
  return r;
}

}  // namespace spectral
