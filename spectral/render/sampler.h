// Counter-based random numbers: the value of dimension d of sample s of pixel (x, y) under a seed
// is a pure hash of (seed, x, y, s, d). Nothing carries over between pixels or samples, so an image
// is the same whatever the number of threads or the order of tiles. Inline: the renderer makes a
// sampler and draws from it for every sample.
#pragma once
#include <array>
#include <cstdint>

namespace spectral {

class Sampler {
 public:
  // Each coordinate is folded in through its own round of mixing, so keys of neighbouring
  // pixels and samples are unrelated.
  Sampler(std::uint64_t seed, std::uint32_t x, std::uint32_t y, std::uint32_t sample)
      : Sampler(SeedKey(seed), x, y, sample) {}
  // The seed's own round of mixing, done once for all the samplers of a render.
  struct SeedKey {
    explicit SeedKey(std::uint64_t seed) : mixed(mix(seed)) {}
    std::uint64_t mixed;
  };
  Sampler(SeedKey seed, std::uint32_t x, std::uint32_t y, std::uint32_t sample)
      : key_(mix(mix(seed.mixed ^ (static_cast<std::uint64_t>(x) << 32 | y)) ^ sample)), x_(x), y_(y), sample_(sample) {}

  // The next dimension, uniform in [0, 1).
  float get1D() {
    // The dimension is spread by an odd 64-bit multiplier before mixing (any odd constant keeps
    // the map one-to-one; this one is 2^64/φ rounded to an odd integer).
    const std::uint64_t h = mix(key_ ^ (static_cast<std::uint64_t>(dim_++) * 0x9E3779B97F4A7C15ull));
    // The top 24 bits: every value is exactly representable and strictly below 1.
    return static_cast<float>(h >> 40) * 0x1.0p-24f;
  }
  std::array<float, 2> get2D() { return {get1D(), get1D()}; }
  std::uint32_t dimension() const { return dim_; }
  // Jumps to a fixed dimension (so that a feature added later does not shift the others).
  void setDimension(std::uint32_t d) { dim_ = d; }

  // The 64-bit mixing function used for the hash (exposed for tests): the finaliser of
  // SplitMix64 (constants from Steele, Lea and Flood, "Fast splittable pseudorandom number
  // generators", OOPSLA 2014, as used in Vigna's splitmix64), a bijection of 64-bit integers
  // with full avalanche.
  static std::uint64_t mix(std::uint64_t v) {
    v += 0x9E3779B97F4A7C15ull;
    v = (v ^ (v >> 30)) * 0xBF58476D1CE4E5B9ull;
    v = (v ^ (v >> 27)) * 0x94D049BB133111EBull;
    return v ^ (v >> 31);
  }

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
