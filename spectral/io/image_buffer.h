// A plain interleaved float image: what the film hands to the writers.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "../core/large_buffer.h"

namespace spectral {

struct ImageBuffer {
  int width = 0, height = 0, channels = 0;
  LargeVector<float> data;  // row-major, channels interleaved, row 0 at the top (core/large_buffer.h)

  ImageBuffer() = default;
  ImageBuffer(int w, int h, int c)
      : width(w), height(h), channels(c), data(static_cast<size_t>(w) * h * c, 0.0f) {}

  size_t index(int x, int y, int c = 0) const {
    return (static_cast<size_t>(y) * width + x) * channels + c;
  }
  float& at(int x, int y, int c) { return data[index(x, y, c)]; }
  float at(int x, int y, int c) const { return data[index(x, y, c)]; }
  size_t pixelCount() const { return static_cast<size_t>(width) * height; }
};

}  // namespace spectral
