#include "camera.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace spectral {

namespace {
// v itself, unless its squared length overflows float (a component beyond ~1.8e19): then v over
// its largest component, the same direction with a length Imath can compute.
Imath::V3f scaledForLength(const Imath::V3f& v) {
  if (std::isfinite(v.length2())) return v;
  const float m = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  return v / m;
}
}  // namespace

PinholeCamera::PinholeCamera(const Camera& c) : position_(c.position), width_(c.width), height_(c.height) {
  if (c.width <= 0 || c.height <= 0)
    throw std::invalid_argument(fmt::format("camera: resolution must be positive, got {}x{}", c.width, c.height));
  if (!(c.fovDeg > 0.0f && c.fovDeg < 180.0f))
    throw std::invalid_argument(fmt::format("camera: fov must lie strictly between 0 and 180 degrees, got {}", c.fovDeg));
  Imath::V3f f = c.lookAt - c.position;
  if (!std::isfinite(f.x) || !std::isfinite(f.y) || !std::isfinite(f.z))
    throw std::invalid_argument("camera: look_at - position must be finite (both points within the float range)");
  f = scaledForLength(f);
  const float fl = f.length();
  if (!(fl > 0.0f))
    throw std::invalid_argument("camera: look_at must differ from position");
  forward_ = f / fl;
  const Imath::V3f up = scaledForLength(c.up);
  const Imath::V3f r = up.cross(forward_);
  const float rl = r.length();
  if (!(rl > 1e-6f * up.length()) || !(rl > 0.0f))
    throw std::invalid_argument("camera: up must not be zero or parallel to the view direction (look_at - position)");
  right_ = r / rl;
  up_ = forward_.cross(right_);
  tanHalfY_ = std::tan(0.5f * c.fovDeg * std::numbers::pi_v<float> / 180.0f);
  tanHalfX_ = tanHalfY_ * static_cast<float>(c.width) / static_cast<float>(c.height);
  twoOverW_ = 2.0f / static_cast<float>(c.width);
  twoOverH_ = 2.0f / static_cast<float>(c.height);
}


}  // namespace spectral
