#include "spectral/core/vector_length.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace spectral;

namespace {
bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace

// vectorLength and unitVector stand in for Imath's length() and normalized() in the hot path:
// they must give the same bits for every input, the tiny, zero, subnormal, huge, infinite and
// NaN vectors included (these take Imath's own detour).
TEST(VectorLength, SameBitsAsImath) {
  const float tiny = std::numeric_limits<float>::min(), sub = std::numeric_limits<float>::denorm_min();
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<Imath::V3f> vs = {{0, 0, 0},       {1, 0, 0},          {-0.0f, 0, 0},         {tiny, tiny, tiny},
                                {sub, 0, sub},   {1e-20f, 0, 0},     {1e-19f, 1e-19f, 0},   {3e38f, 3e38f, 3e38f},
                                {inf, 0, 0},     {nan, 1, 0},        {1e-30f, -2e-30f, 0}, {0.3f, -0.4f, 0.5f}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), e(-45.0f, 38.0f);
  for (int i = 0; i < 20000; ++i) {
    const float s = std::pow(10.0f, e(rng));
    vs.emplace_back(u(rng) * s, u(rng) * s, u(rng) * s);
  }
  for (const Imath::V3f& v : vs) {
    ASSERT_TRUE(sameBits(vectorLength(v), v.length())) << v.x << " " << v.y << " " << v.z;
    const Imath::V3f a = unitVector(v), b = v.normalized();
    ASSERT_TRUE(sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.z, b.z)) << v.x << " " << v.y << " " << v.z;
  }
}
