#include "film.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace spectral {

namespace {
constexpr int kTableSize = static_cast<int>(kLambdaRange) + 1;  // 360..830 at 1 nm: 471 knots
}

namespace {
// The 1 nm table of an observer, built once per process (every film and every tile window of a
// render shares it: building it costs 1 413 spectrum evaluations). One 8-float record per knot i:
// x̄, ȳ, z̄, 0 at λ_i and their steps to the next knot (0 at 830 nm), so that interpolation at
// exactly 830 nm needs no branch and weightedSum loads a knot's record in two 16-byte loads; a
// last record of zeros, which weightedSum reads for a wavelength outside the table.
std::vector<float> buildCmfTable(Observer o) {
  const double norm = 1.0 / cmfYIntegral(o);
  std::vector<float> v(3 * kTableSize);
  for (int i = 0; i < kTableSize; ++i)
    for (int a = 0; a < 3; ++a) v[static_cast<size_t>(3 * i + a)] = static_cast<float>(cmf(o, a)(kLambdaMin + static_cast<float>(i)) * norm);
  std::vector<float> t(8 * (kTableSize + 1), 0.0f);
  for (int i = 0; i < kTableSize; ++i)
    for (int a = 0; a < 3; ++a) {
      const float here = v[static_cast<size_t>(3 * i + a)];
      t[static_cast<size_t>(8 * i + a)] = here;
      t[static_cast<size_t>(8 * i + 4 + a)] = i + 1 < kTableSize ? v[static_cast<size_t>(3 * (i + 1) + a)] - here : 0.0f;
    }
  return t;
}
}  // namespace

CmfLookup::CmfLookup(Observer o) {
  static const std::vector<float> cie1931 = buildCmfTable(Observer::CIE1931_2deg);
  static const std::vector<float> cie1964 = buildCmfTable(Observer::CIE1964_10deg);
  xyz_ = (o == Observer::CIE1931_2deg ? cie1931 : cie1964).data();
}

Film::Film(const FilmOptions& o) : opt_(o), cmf_(o.observer) {
  if (o.width <= 0 || o.height <= 0)
    throw std::invalid_argument(fmt::format("film: size must be positive, got {}x{}", o.width, o.height));
  if (o.spectralBins < 0)
    throw std::invalid_argument(fmt::format("film: spectral bin count must be >= 0, got {}", o.spectralBins));
  const size_t n = static_cast<size_t>(o.width) * o.height;
  xyz_.assign(n, Imath::V3d(0.0));
  weight_.assign(n, 0.0);
  if (o.moments) {
    weight2_.assign(n, 0.0);
    xyz2_.assign(n, Imath::V3d(0.0));
  }
  bins_.assign(n * static_cast<size_t>(o.spectralBins), 0.0);
}

float Film::binWidth() const { return opt_.spectralBins > 0 ? kLambdaRange / opt_.spectralBins : 0.0f; }

float Film::binCenter(int b) const { return kLambdaMin + (static_cast<float>(b) + 0.5f) * binWidth(); }

// The estimator of the mean radiance over bin B = [a, a + Δ):
//   (1/Δ) ∫_B L dλ = E[ L(λ)·1_B(λ) / (Δ·p(λ)) ],
// so each wavelength adds L/p / Δ to its bin (the caller has already applied weight / N).
void Film::addToBin(size_t p, float lambda, float value) {
  const int nb = opt_.spectralBins;
  const float f = (lambda - kLambdaMin) / kLambdaRange * static_cast<float>(nb);
  if (!(f >= 0.0f && f <= static_cast<float>(nb))) return;
  const int b = std::min(static_cast<int>(f), nb - 1);  // λ = 830 nm belongs to the last bin
  bins_[p * nb + b] += static_cast<double>(value) / binWidth();
}

Film::PixelSums Film::pixelSums(int x, int y) const {
  const size_t p = static_cast<size_t>(y) * opt_.width + x;
  PixelSums s;
  s.xyz = xyz_[p];
  s.weight = weight_[p];
  if (opt_.moments) {
    s.xyz2 = xyz2_[p];
    s.weight2 = weight2_[p];
  }
  return s;
}

Imath::V3d Film::pixelXyz(int x, int y) const {
  const size_t p = static_cast<size_t>(y) * opt_.width + x;
  const double w = weight_[p];
  return w != 0.0 ? xyz_[p] / w : Imath::V3d(0.0);
}

double Film::pixelBin(int x, int y, int b) const {
  const size_t p = static_cast<size_t>(y) * opt_.width + x;
  const double w = weight_[p];
  return w != 0.0 ? bins_[p * opt_.spectralBins + b] / w : 0.0;
}

ImageBuffer Film::xyzImage() const {
  ImageBuffer img(opt_.width, opt_.height, 3);
  for (int y = 0; y < opt_.height; ++y)
    for (int x = 0; x < opt_.width; ++x) {
      const Imath::V3d v = pixelXyz(x, y);
      const double m = kMaxXyz;
      img.at(x, y, 0) = static_cast<float>(std::clamp(v.x, -m, m));
      img.at(x, y, 1) = static_cast<float>(std::clamp(v.y, -m, m));
      img.at(x, y, 2) = static_cast<float>(std::clamp(v.z, -m, m));
    }
  return img;
}

ImageBuffer Film::binImage() const {
  ImageBuffer img(opt_.width, opt_.height, opt_.spectralBins);
  for (int y = 0; y < opt_.height; ++y)
    for (int x = 0; x < opt_.width; ++x)
      for (int b = 0; b < opt_.spectralBins; ++b) {
        const double m = std::numeric_limits<float>::max();
        img.at(x, y, b) = static_cast<float>(std::clamp(pixelBin(x, y, b), -m, m));
      }
  return img;
}

void Film::merge(const Film& other) {
  if (other.opt_.width != opt_.width || other.opt_.height != opt_.height ||
      other.opt_.spectralBins != opt_.spectralBins || other.opt_.observer != opt_.observer ||
      other.opt_.moments != opt_.moments)
    throw std::invalid_argument(fmt::format("film: cannot merge a {}x{} film with {} bins into a {}x{} film with {} bins",
                                            other.opt_.width, other.opt_.height, other.opt_.spectralBins,
                                            opt_.width, opt_.height, opt_.spectralBins));
  for (size_t i = 0; i < xyz_.size(); ++i) {
    xyz_[i] += other.xyz_[i];
    weight_[i] += other.weight_[i];
  }
  for (size_t i = 0; i < weight2_.size(); ++i) {
    weight2_[i] += other.weight2_[i];
    xyz2_[i] += other.xyz2_[i];
  }
  for (size_t i = 0; i < bins_.size(); ++i) bins_[i] += other.bins_[i];
}

void Film::addWindow(const Film& w, int x0, int y0) {
  if (w.opt_.spectralBins != opt_.spectralBins || w.opt_.observer != opt_.observer || w.opt_.moments != opt_.moments || x0 < 0 || y0 < 0 ||
      x0 + w.opt_.width > opt_.width || y0 + w.opt_.height > opt_.height)
    throw std::invalid_argument(fmt::format("film: a {}x{} window at ({}, {}) with {} bins does not fit a {}x{} film with {} bins",
                                            w.opt_.width, w.opt_.height, x0, y0, w.opt_.spectralBins, opt_.width,
                                            opt_.height, opt_.spectralBins));
  const size_t nb = static_cast<size_t>(opt_.spectralBins);
  for (int y = 0; y < w.opt_.height; ++y)
    for (int x = 0; x < w.opt_.width; ++x) {
      const size_t q = static_cast<size_t>(y) * w.opt_.width + x;
      const size_t p = static_cast<size_t>(y + y0) * opt_.width + (x + x0);
      xyz_[p] += w.xyz_[q];
      weight_[p] += w.weight_[q];
      if (opt_.moments) {
        weight2_[p] += w.weight2_[q];
        xyz2_[p] += w.xyz2_[q];
      }
      for (size_t b = 0; b < nb; ++b) bins_[p * nb + b] += w.bins_[q * nb + b];
    }
}

void Film::appendSums(std::vector<double>& out) const {
  out.reserve(out.size() + sumCount());
  const size_t nb = static_cast<size_t>(opt_.spectralBins);
  for (size_t p = 0; p < xyz_.size(); ++p) {
    out.insert(out.end(), {xyz_[p].x, xyz_[p].y, xyz_[p].z, weight_[p]});
    if (opt_.moments) out.insert(out.end(), {weight2_[p], xyz2_[p].x, xyz2_[p].y, xyz2_[p].z});
    out.insert(out.end(), bins_.begin() + static_cast<std::ptrdiff_t>(p * nb), bins_.begin() + static_cast<std::ptrdiff_t>((p + 1) * nb));
  }
}

void Film::readSums(const double* s, size_t count) {
  if (count != sumCount())
    throw std::invalid_argument(fmt::format("film: {} sums for a {}x{} film with {} bins, which holds {}", count,
                                            opt_.width, opt_.height, opt_.spectralBins, sumCount()));
  const size_t nb = static_cast<size_t>(opt_.spectralBins);
  const size_t m = opt_.moments ? 4 : 0;
  for (size_t p = 0; p < xyz_.size(); ++p, s += sumsPerPixel()) {
    xyz_[p] = Imath::V3d(s[0], s[1], s[2]);
    weight_[p] = s[3];
    if (m) {
      weight2_[p] = s[4];
      xyz2_[p] = Imath::V3d(s[5], s[6], s[7]);
    }
    std::copy(s + 4 + m, s + 4 + m + nb, bins_.begin() + static_cast<std::ptrdiff_t>(p * nb));
  }
}

}  // namespace spectral

namespace spectral {

Imath::V3d CmfLookup::integral(const Spectrum& s) const {
  // The trapezoid rule on a 0.05 nm grid: both the CMF look-up and every Spectrum form are
  // piecewise linear (or smooth) at 1 nm or coarser, so this is exact to ~1e-7 relative.
  constexpr int kSteps = static_cast<int>(kLambdaRange * 20.0f);
  const double h = static_cast<double>(kLambdaRange) / kSteps;
  Imath::V3d sum(0.0);
  for (int i = 0; i <= kSteps; ++i) {
    const float l = kLambdaMin + static_cast<float>(i * h);
    const Imath::V3f c = (*this)(std::min(l, kLambdaMax)) * s(l);
    const double w = (i == 0 || i == kSteps) ? 0.5 : 1.0;
    sum += Imath::V3d(c.x, c.y, c.z) * w;
  }
  return sum * h;
}

}  // namespace spectral
