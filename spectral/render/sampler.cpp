#include "sampler.h"

namespace spectral {

// The finaliser of SplitMix64 (constants from Steele, Lea and Flood, "Fast splittable
// pseudorandom number generators", OOPSLA 2014, as used in Vigna's splitmix64): a bijection
// of 64-bit integers with full avalanche.
std::uint64_t Sampler::mix(std::uint64_t v) {
  v += 0x9E3779B97F4A7C15ull;
  v = (v ^ (v >> 30)) * 0xBF58476D1CE4E5B9ull;
  v = (v ^ (v >> 27)) * 0x94D049BB133111EBull;
  return v ^ (v >> 31);
}

// Each coordinate is folded in through its own round of mixing, so keys of neighbouring
// pixels and samples are unrelated.
Sampler::Sampler(std::uint64_t seed, std::uint32_t x, std::uint32_t y, std::uint32_t sample)
    : x_(x), y_(y), sample_(sample) {
  std::uint64_t k = mix(seed);
  k = mix(k ^ (static_cast<std::uint64_t>(x) << 32 | y));
  key_ = mix(k ^ sample);
}

float Sampler::get1D() {
  // The dimension is spread by an odd 64-bit multiplier before mixing (any odd constant keeps
  // the map one-to-one; this one is 2^64/φ rounded to an odd integer).
  const std::uint64_t h = mix(key_ ^ (static_cast<std::uint64_t>(dim_++) * 0x9E3779B97F4A7C15ull));
  // The top 24 bits: every value is exactly representable and strictly below 1.
  return static_cast<float>(h >> 40) * 0x1.0p-24f;
}

}  // namespace spectral
