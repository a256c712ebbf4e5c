// The pinhole camera of the scene file: position, look_at, up, vertical field of view, image size.
// Axes as in POV-Ray (left-handed): seen through the camera, screen right is up × forward, so
// with up = +y and forward = +z, +x is to the right. Pixel (0, 0) is the top-left pixel.
#pragma once
#include "../core/vector_length.h"
#include "../scene/scene.h"
#include "ray.h"

namespace spectral {

class PinholeCamera {
 public:
  // Throws std::invalid_argument for position = look_at, up parallel to the view direction,
  // a field of view outside (0°, 180°) or a non-positive resolution.
  explicit PinholeCamera(const Camera& c);

  int width() const { return width_; }
  int height() const { return height_; }

  // The ray through the film point (px, py), in pixels from the image's top-left corner
  // (pixel (x, y) covers [x, x+1) × [y, y+1)). The direction is unit length. (Inline: one per
  // camera sample.)
  Ray generateRay(float px, float py) const {
    const float sx = (px * twoOverW_ - 1.0f) * tanHalfX_;
    const float sy = (1.0f - py * twoOverH_) * tanHalfY_;
    Ray r;
    r.origin = position_;
    r.dir = unitVector(forward_ + sx * right_ + sy * up_);
    return r;
  }

  const Imath::V3f& position() const { return position_; }
  const Imath::V3f& forward() const { return forward_; }
  const Imath::V3f& right() const { return right_; }
  const Imath::V3f& up() const { return up_; }
  float tanHalfFovY() const { return tanHalfY_; }

 private:
  Imath::V3f position_, forward_, right_, up_;
  float tanHalfY_ = 0.0f, tanHalfX_ = 0.0f;
  int width_ = 0, height_ = 0;
  // 2/width and 2/height: a product per camera ray instead of a division (the division's
  // latency began each ray's chain; bench_render's primary ray 83.9 → 81.0 ns).
  float twoOverW_ = 0.0f, twoOverH_ = 0.0f;
};

}  // namespace spectral
