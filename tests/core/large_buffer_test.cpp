#include "spectral/core/large_buffer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>

namespace spectral {
namespace {

// A frame-sized buffer starts on a 2 MiB boundary (so that huge pages can back all of it), holds
// what is written to it, and is zero-initialised by the vector as always; a small one is an
// ordinary allocation.
TEST(LargeBuffer, FrameSizedBuffersAreHugePageAligned) {
  LargeVector<double> big(1280 * 720 * 4, 0.0);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(big.data()) % kHugePageBytes, 0u);
  for (double v : big) ASSERT_EQ(v, 0.0);
  for (size_t i = 0; i < big.size(); i += 4097) big[i] = static_cast<double>(i);
  for (size_t i = 0; i < big.size(); i += 4097) ASSERT_EQ(big[i], static_cast<double>(i));
  big.resize(10);  // shrinking keeps the allocation; shrink_to_fit moves to a small one
  big.shrink_to_fit();
  EXPECT_EQ(big.size(), 10u);
  LargeVector<float> small(16, 1.5f);
  EXPECT_EQ(small[15], 1.5f);
  LargeVector<float> copy = small;  // allocators compare equal: copies and moves are plain
  LargeVector<float> moved = std::move(copy);
  EXPECT_EQ(moved, small);
}

}  // namespace
}  // namespace spectral
