#include "path_pixel_error.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace spectral {

PixelErrorFilm::PixelErrorFilm(const Film& film) : width_(film.width()), height_(film.height()) {
  if (!film.options().moments) throw std::invalid_argument("pixel errors: the film keeps no second moments (FilmOptions::moments)");
  const size_t n = static_cast<size_t>(width_) * height_;
  w1_.resize(n);
  w2_.resize(n);
  s1_.resize(n);
  s2_.resize(n);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const size_t p = static_cast<size_t>(y) * width_ + x;
      const Film::PixelSums s = film.pixelSums(x, y);
      w1_[p] = s.weight;
      w2_[p] = s.weight2;
      s1_[p] = s.xyz;
      s2_[p] = s.xyz2;
    }
}

Imath::V3d PixelErrorFilm::mean(int x, int y) const {
  const size_t p = static_cast<size_t>(y) * width_ + x;
  return w1_[p] != 0.0 ? s1_[p] / w1_[p] : Imath::V3d(0.0);
}

Imath::V3d PixelErrorFilm::standardError(int x, int y) const {
  const size_t p = static_cast<size_t>(y) * width_ + x;
  if (!(w2_[p] > 0.0)) return Imath::V3d(0.0);
  const double n = w1_[p] * w1_[p] / w2_[p];
  if (!(n > 1.0 + 1e-9)) return Imath::V3d(0.0);
  const Imath::V3d m = s1_[p] / w1_[p];
  Imath::V3d s;
  for (int c = 0; c < 3; ++c) {
    const double var = std::max(0.0, s2_[p][c] / w1_[p] - m[c] * m[c]);
    s[c] = std::sqrt(var / (n - 1.0));
  }
  return s;
}

ImageBuffer PixelErrorFilm::image() const {
  ImageBuffer img(width_, height_, 3);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const Imath::V3d s = standardError(x, y);
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = static_cast<float>(std::min(s[c], 3.0e38));
    }
  return img;
}

double PixelErrorFilm::meanRelativeError() const {
  double sigma = 0.0, value = 0.0;
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      sigma += standardError(x, y).y;
      value += std::fabs(mean(x, y).y);
    }
  return value > 0.0 ? sigma / value : 0.0;
}

bool PixelErrorFilm::complete() const {
  for (size_t p = 0; p < w1_.size(); ++p)
    if (!(w2_[p] > 0.0) || !(w1_[p] * w1_[p] / w2_[p] > 1.0 + 1e-9)) return false;
  return true;
}

}  // namespace spectral
