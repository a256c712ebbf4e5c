#include "pixel_filter.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace spectral {

PixelFilter::PixelFilter(const PixelFilterSpec& spec) : spec_(spec) {
  if (!(spec.radius > 0.0f) || !std::isfinite(spec.radius))
    throw std::invalid_argument(fmt::format("render: the pixel filter's radius must be positive, got {}", spec.radius));
  if (spec.type == PixelFilterType::Gaussian) {
    if (!(spec.sigma > 0.0f) || !std::isfinite(spec.sigma))
      throw std::invalid_argument(fmt::format("render: the Gaussian filter's sigma must be positive, got {}", spec.sigma));
    const double r = spec.radius, s = spec.sigma;
    const double tail = std::exp(-r * r / (2 * s * s));
    const double z = s * std::sqrt(2 * std::numbers::pi) * std::erf(r / (s * std::numbers::sqrt2)) - 2 * r * tail;
    if (!(z > 0.0))
      throw std::invalid_argument(fmt::format("render: the Gaussian filter (radius {}, sigma {}) has no area", r, s));
    gaussTail_ = static_cast<float>(tail);
    gaussNorm_ = static_cast<float>(1.0 / z);
  }
}

float PixelFilter::eval1D(float x) const {
  const float r = spec_.radius;
  const float ax = std::fabs(x);
  if (!(ax < r)) return 0.0f;
  switch (spec_.type) {
    case PixelFilterType::Box: return 0.5f / r;
    case PixelFilterType::Gaussian: {
      const float s = spec_.sigma;
      return std::max(0.0f, std::exp(-x * x / (2.0f * s * s)) - gaussTail_) * gaussNorm_;
    }
    case PixelFilterType::Mitchell: {
      const float B = spec_.b, C = spec_.c;
      const float t = 2.0f * ax / r, t2 = t * t, t3 = t2 * t;
      float k = 0.0f;
      if (t < 1.0f)
        k = (12.0f - 9.0f * B - 6.0f * C) * t3 + (-18.0f + 12.0f * B + 6.0f * C) * t2 + (6.0f - 2.0f * B);
      else
        k = (-B - 6.0f * C) * t3 + (6.0f * B + 30.0f * C) * t2 + (-12.0f * B - 48.0f * C) * t + (8.0f * B + 24.0f * C);
      return k / 6.0f * 2.0f / r;
    }
  }
  return 0.0f;
}

}  // namespace spectral
