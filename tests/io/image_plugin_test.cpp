// The image module's load time: counted once, by the first imagePlugin(), and kept for
// `spectral render --print-time` to take off the render's time (cmd_render.cpp).
#include "spectral/io/image_plugin.h"

#include <gtest/gtest.h>

using namespace spectral;

TEST(ImagePlugin, LoadTimeIsMeasuredOnceAndKept) {
  const ImagePlugin& p = imagePlugin();
  ASSERT_NE(p.read, nullptr);
  ASSERT_NE(p.write8, nullptr);
  const double first = imagePluginLoadSeconds();
  // dlopen of a real shared object with OpenImageIO behind it takes far more than a nanosecond.
  EXPECT_GT(first, 1e-9);
  EXPECT_LT(first, 60.0);
  (void)imagePlugin();  // loaded already: nothing more is counted
  EXPECT_EQ(imagePluginLoadSeconds(), first);
}
