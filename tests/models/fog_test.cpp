// Fog / depth cueing (spectral/models/README.md, "Fog"): I = k·I_o + (1 − k)·I_N with k falling
// linearly from k_max (at the near distance and closer) to k_min (at the far distance and
// beyond): checked at near, middle and far distances, and outside them.
#include <gtest/gtest.h>

#include <limits>

#include "spectral/models/fog.h"

using namespace spectral;

TEST(Fog, BlendAtNearMiddleAndFar) {
  Fog f;
  f.nearDistance = 2.0f;
  f.farDistance = 10.0f;
  f.kMax = 0.9f;
  f.kMin = 0.2f;
  EXPECT_FLOAT_EQ(fogWeight(f, 2.0f), 0.9f);                // near
  EXPECT_FLOAT_EQ(fogWeight(f, 6.0f), 0.55f);               // middle: (0.9 + 0.2)/2
  EXPECT_FLOAT_EQ(fogWeight(f, 4.0f), 0.2f + 0.7f * 0.75f);  // a quarter of the way
  EXPECT_FLOAT_EQ(fogWeight(f, 10.0f), 0.2f);               // far
  EXPECT_FLOAT_EQ(fogWeight(f, 0.5f), 0.9f);                // clamped before near
  EXPECT_FLOAT_EQ(fogWeight(f, 1e6f), 0.2f);                // clamped after far
  EXPECT_FLOAT_EQ(fogWeight(f, std::numeric_limits<float>::infinity()), 0.2f);

  const SampledSpectrum<4> Io(std::array<float, 4>{1.0f, 0.5f, 0.0f, 2.0f});
  const SampledSpectrum<4> IN(std::array<float, 4>{0.2f, 0.4f, 0.6f, 0.8f});
  for (float l : {2.0f, 6.0f, 10.0f}) {
    const float k = fogWeight(f, l);
    const auto I = applyFog(Io, IN, k);
    for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(I[i], k * Io[i] + (1 - k) * IN[i]) << "l = " << l;
  }
  // GL_LINEAR fog is the case k_max = 1, k_min = 0: k = (far − l)/(far − near).
  Fog gl;
  gl.nearDistance = 1;
  gl.farDistance = 5;
  EXPECT_FLOAT_EQ(fogWeight(gl, 2.0f), 0.75f);
  EXPECT_TRUE(fogIsActive(gl));
  gl.kMin = gl.kMax = 1.0f;
  EXPECT_FALSE(fogIsActive(gl));
}

TEST(Fog, NearEqualToFarIsAStep) {
  Fog f;
  f.nearDistance = f.farDistance = 3.0f;
  f.kMax = 1.0f;
  f.kMin = 0.0f;
  EXPECT_EQ(fogWeight(f, 2.999f), 1.0f);
  EXPECT_EQ(fogWeight(f, 3.0f), 1.0f);
  EXPECT_EQ(fogWeight(f, 3.001f), 0.0f);
}
