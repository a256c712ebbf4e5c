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

// reversedUnit: a direction already unit to float rounding is reversed bit for bit (the
// camera's normalised rays, the shading's viewer direction); any other is normalised as
// unitVector(−d) does it, zero and tiny vectors included. Either way the result is unit to
// 5e-7 (the 1e-6 band on |d|², halved by the square root).
TEST(VectorLength, ReversedUnitKeepsUnitDirectionsAndNormalisesOthers) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), s(0.1f, 10.0f);
  int kept = 0, normalised = 0;
  for (int i = 0; i < 20000; ++i) {
    const Imath::V3f v(u(rng), u(rng), u(rng));
    if (v.length2() < 1e-6f) continue;
    const Imath::V3f d = unitVector(v);  // unit to rounding, as a camera ray's direction
    const Imath::V3f r = reversedUnit(d);
    ASSERT_TRUE(sameBits(r.x, -d.x) && sameBits(r.y, -d.y) && sameBits(r.z, -d.z)) << d.x << " " << d.y << " " << d.z;
    ++kept;
    const Imath::V3f w = v * s(rng);  // scaled away from unit length (unless s ≈ 1/|v|)
    const Imath::V3f q = reversedUnit(w), ref = unitVector(-w);
    if (std::abs(w.length2() - 1.0f) > 1e-6f) {
      ASSERT_TRUE(sameBits(q.x, ref.x) && sameBits(q.y, ref.y) && sameBits(q.z, ref.z)) << w.x << " " << w.y << " " << w.z;
      ++normalised;
    }
    EXPECT_NEAR(q.length(), 1.0f, 5e-7f);
    EXPECT_NEAR(r.length(), 1.0f, 5e-7f);
  }
  EXPECT_GT(kept, 19000);
  EXPECT_GT(normalised, 19000);
  const Imath::V3f zero = reversedUnit(Imath::V3f(0.0f));
  EXPECT_EQ(zero, Imath::V3f(0.0f));
  const Imath::V3f tiny = reversedUnit(Imath::V3f(1e-30f, 0.0f, 0.0f));
  EXPECT_EQ(tiny, Imath::V3f(-1.0f, 0.0f, 0.0f));
}
