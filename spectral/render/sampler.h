// Counter-based random numbers: the value of dimension d of sample s of pixel (x, y) under a seed
// is a pure hash of (seed, x, y, s, d). Nothing carries over between pixels or samples, so an image
// is the same whatever the number of threads or the order of tiles.
#pragma once
#include <array>
#include <cstdint>

namespace spectral {

class Sampler {
 public:
  Sampler(std::uint64_t seed, std::uint32_t x, std::uint32_t y, std::uint32_t sample);

  // The next dimension, uniform in [0, 1).
  float get1D();
  std::array<float, 2> get2D() { return {get1D(), get1D()}; }
  std::uint32_t dimension() const { return dim_; }
  // Jumps to a fixed dimension (so that a feature added later does not shift the others).
  void setDimension(std::uint32_t d) { dim_ = d; }

  // The 64-bit mixing function used for the hash (exposed for tests).
  static std::uint64_t mix(std::uint64_t v);

  // The pixel and sample the sampler was made for (screen-door transparency masks by pixel).
  std::uint32_t pixelX() const { return x_; }
  std::uint32_t pixelY() const { return y_; }
  std::uint32_t sampleIndex() const { return sample_; }

 private:
  std::uint64_t key_;
  std::uint32_t dim_ = 0;
  std::uint32_t x_ = 0, y_ = 0, sample_ = 0;
};

}  // namespace spectral
