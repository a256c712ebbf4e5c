// The global models' skips: the same image, less work counted (RayCounters).
//  - No refraction rays without transmission: an opaque scene under Whitted and Hall traces no
//    refracted ray; with the skip off it traces one (of weight 0) from every surface and gives the
//    same image bit for bit.
//  - Adaptive termination: a threshold cuts branches (counted) and changes the image by less than
//    the threshold times the largest radiance.
//  - Depth: max_depth 0 traces no secondary ray at all.
// (One path for all wavelengths without dispersion: dispersion_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>

#include "global_test_util.h"
#include "spectral/render/renderer.h"

using namespace spectral;

namespace {

Scene mirrors(GlobalAlgorithm algo, bool withGlass) {
  Scene s = gt::baseScene(32, 24);
  s.render.algorithm = algo;
  s.render.maxDepth = 6;
  Material m = build::phong(Spectrum::table({360, 830}, {0.3f, 0.6f}), Spectrum::constant(0.6f), 20, "mirror");
  m.ior = Ior::constant(1.8f);
  m.hasIor = true;
  const int mm = build::addMaterial(s, m);
  s.shapes.push_back(build::sphere({-0.8f, 0, 0}, 0.7f, mm));
  s.shapes.push_back(build::sphere({0.8f, 0, 0.3f}, 0.7f, withGlass ? build::addMaterial(s, build::glass(1.5f, 0.9f, 1.0f)) : mm));
  s.lights = {build::ambientLight(Spectrum::constant(0.2f)), build::pointLight({1, 3, -4}, Spectrum::constant(10.0f))};
  // Something to reflect behind the camera and around.
  const int em = build::addMaterial(s, build::emitter(Spectrum::constant(0.5f)));
  s.shapes.push_back(build::quad({-50, -3, -50}, {0, 0, 100}, {100, 0, 0}, em));  // floor y = −3 facing up
  return s;
}

RenderOptions opts() {
  RenderOptions o;
  o.wavelengths = 8;
  o.spp = 2;
  o.progress = false;
  return o;
}

}  // namespace

TEST(GlobalSkips, NoRefractionRaysWithoutTransmission) {
  for (auto algo : {GlobalAlgorithm::Whitted, GlobalAlgorithm::Hall}) {
    const Scene s = mirrors(algo, false);
    RenderOptions on = opts(), off = opts();
    off.skip.transmission = false;
    Renderer a(s, on), b(s, off);
    const Film fa = a.render(), fb = b.render();
    EXPECT_EQ(a.stats().rays.refracted, 0u);
    EXPECT_GT(b.stats().rays.refracted, 0u);
    EXPECT_GT(b.stats().rays.secondary, a.stats().rays.secondary);
    EXPECT_GT(a.stats().rays.secondary, 0u);  // the mirrors reflect
    for (int y = 0; y < fa.height(); ++y)
      for (int x = 0; x < fa.width(); ++x) EXPECT_EQ(fa.pixelXyz(x, y), fb.pixelXyz(x, y)) << x << "," << y;
  }
}

TEST(GlobalSkips, TransmittingSceneTracesRefractionRays) {
  const Scene s = mirrors(GlobalAlgorithm::Hall, true);
  Renderer r(s, opts());
  r.render();
  EXPECT_GT(r.stats().rays.refracted, 0u);
}

TEST(GlobalSkips, AdaptiveTerminationCutsBranchesWithinItsBound) {
  // Two mirror spheres (no glass): every ray tree is a chain (one reflected ray per hit), so at
  // most one branch per camera ray is cut, of weight W ≤ t. Every term is non-negative, so the cut
  // image is never brighter, and it is darker by at most t·L_b per sample, L_b the radiance the
  // cut branch would have returned. L_b is bounded here by twice the brightest pixel of the exact
  // image (the camera sees the highlights and the emitting floor directly; a reflection adds at
  // most k_s = 0.6 of another such value).
  Scene exact = mirrors(GlobalAlgorithm::Whitted, false), cut = exact;
  exact.render.threshold = 0.0f;
  const float t = 0.25f;  // cuts the third reflection (0.6³ = 0.216)
  cut.render.threshold = t;
  RenderOptions o = opts();
  o.sampling = WavelengthSampling::Even;
  o.pixelSampling = PixelSampling::Center;
  Renderer a(exact, o), b(cut, o);
  const Film fa = a.render(), fb = b.render();
  EXPECT_EQ(a.stats().rays.cutByWeight, 0u);
  EXPECT_GT(b.stats().rays.cutByWeight, 0u);
  EXPECT_LT(b.stats().rays.secondary, a.stats().rays.secondary);
  double peak = 0;
  for (int y = 0; y < fa.height(); ++y)
    for (int x = 0; x < fa.width(); ++x) peak = std::max(peak, fa.pixelXyz(x, y).y);
  int changed = 0;
  for (int y = 0; y < fa.height(); ++y)
    for (int x = 0; x < fa.width(); ++x) {
      const double d = fa.pixelXyz(x, y).y - fb.pixelXyz(x, y).y;
      EXPECT_GE(d, -1e-9 * peak) << x << "," << y;
      EXPECT_LE(d, t * 2 * peak) << x << "," << y;
      changed += d > 0;
    }
  EXPECT_GT(changed, 0);
}

TEST(GlobalSkips, DepthZeroTracesNoSecondaryRays) {
  Scene s = mirrors(GlobalAlgorithm::Hall, true);
  s.render.maxDepth = 0;
  Renderer r(s, opts());
  r.render();
  EXPECT_EQ(r.stats().rays.secondary, 0u);
  EXPECT_GT(r.stats().rays.cutByDepth, 0u);
}

TEST(GlobalSkips, FogBlendsTheCameraRayOfTheGlobalModels) {
  // Fog (spectral/models/README.md, "Fog"): I = k·I_o + (1 − k)·I_N by the distance to the first
  // hit. Whitted with fog against Whitted without it, blended here by the formula.
  Scene plain = mirrors(GlobalAlgorithm::Whitted, true), foggy = plain;
  Fog f;
  f.color = Spectrum::table({360, 830}, {0.2f, 0.6f});
  f.nearDistance = 3.0f;
  f.farDistance = 9.0f;
  f.kMin = 0.1f;
  f.kMax = 0.9f;
  foggy.fog = f;
  const EmbreeScene gp(plain), gf(foggy);
  const WhittedIntegrator<8> ip(plain, gp), iff(foggy, gf);
  const auto w = SampledWavelengths<8>::even(0.5f);
  RayCounters rc;
  for (const Imath::V3f& target : {Imath::V3f(-0.8f, 0, 0), Imath::V3f(0.8f, 0.1f, 0.3f), Imath::V3f(0, -3, 2)}) {
    const Ray r = gt::ray({0, 0, -5}, target - Imath::V3f(0, 0, -5));
    Hit h;
    ASSERT_TRUE(gp.intersect(r, h));
    const float l = h.t;
    const float k = l <= 3.0f ? 0.9f : l >= 9.0f ? 0.1f : 0.1f + 0.8f * (9.0f - l) / 6.0f;
    const auto Lp = gt::li<8>(ip, r, w), Lf = gt::li<8>(iff, r, w, &rc);
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(Lf[i], k * Lp[i] + (1 - k) * f.color(w.lambda[i]), 1e-5f * (1 + Lp[i]));
  }
  EXPECT_EQ(rc.fogBlends, 3u);
}
