// Dispersion: a glass sphere whose n varies with λ (N-BK7) parts the wavelengths — with
// render.dispersion "hero" the refracted branch keeps the hero wavelength with weight N and ends
// the others, with "split" every wavelength follows its own path — while a glass of constant n
// keeps all N wavelengths on one path. The sphere (k_t = 1, no reflection, Whitted) stands in
// front of an emitter of radiance E, so that everything the camera sees through it is E.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "global_test_util.h"
#include "spectral/color/colorimetry.h"
#include "spectral/color/ior_catalog.h"
#include "spectral/render/renderer.h"
#include "spectral/scene/scene_loader.h"

using namespace spectral;

namespace {

constexpr float kE = 2.0f;

Scene sphereScene(bool dispersive, int w = 24, int h = 18, DispersionMode mode = DispersionMode::Hero) {
  Scene s = gt::baseScene(w, h);
  s.render.algorithm = GlobalAlgorithm::Whitted;
  s.render.dispersion = mode;
  Material g = build::glass(1.5168f);
  if (dispersive) g.ior = namedIor("N-BK7");
  const int gm = build::addMaterial(s, g);
  const int em = build::addMaterial(s, build::emitter(Spectrum::constant(kE)));
  s.shapes.push_back(build::sphere({0, 0, 0}, 1.0f, gm));
  s.shapes.push_back(build::quad({-50, -50, 4}, {0, 100, 0}, {100, 0, 0}, em));  // behind the sphere, facing it
  return s;
}

RenderOptions options(WavelengthSampling sampling, int spp) {
  RenderOptions o;
  o.wavelengths = 8;
  o.spp = spp;
  o.seed = 7;
  o.sampling = sampling;
  o.progress = false;
  // The constant glass scene is spectrally separable; shading it at one wavelength would hide
  // the path structure these tests look at.
  o.skip.reduceWavelengths = false;
  return o;
}

// The constant glass (32 × 24) rendered with the dispersion skip on (a) and off (b): the skip
// keeps every path whole, without it the refractions split.
struct SkipOnOff {
  Film a, b;
  RayCounters raysA, raysB;
};
SkipOnOff renderSkipOnOff(DispersionMode mode, int spp) {
  const Scene s = sphereScene(false, 32, 24, mode);
  RenderOptions on = options(WavelengthSampling::Visible, spp), off = on;
  off.skip.dispersion = false;
  Renderer ra(s, on), rb(s, off);
  Film fa = ra.render(), fb = rb.render();
  EXPECT_EQ(ra.stats().rays.heroSplits, 0u);
  EXPECT_GT(rb.stats().rays.heroSplits, 0u);
  return {std::move(fa), std::move(fb), ra.stats().rays, rb.stats().rays};
}

}  // namespace

TEST(Dispersion, ADispersiveInterfaceKeepsTheHeroWithWeightN) {
  const auto w = SampledWavelengths<8>::sampleVisible(0.37f);
  const Ray centre = gt::ray({0, 0, -5}, {0, 0, 1});
  {
    RayCounters rc;
    const auto L = gt::traceOnce<WhittedIntegrator>(sphereScene(true), centre, w, &rc);
    // Entering: the split (the hero's branch goes on alone); leaving: no second split.
    EXPECT_EQ(rc.heroSplits, 1u);
    EXPECT_NEAR(L[0], 8.0f * kE, 1e-4f);  // pdf/(pdf/N) = N
    for (int i = 1; i < 8; ++i) EXPECT_EQ(L[i], 0.0f) << i;
    // The film's estimate is the same as for the constant glass at the hero wavelength alone.
  }
  {
    RayCounters rc;
    const auto L = gt::traceOnce<WhittedIntegrator>(sphereScene(false), centre, w, &rc);
    EXPECT_EQ(rc.heroSplits, 0u);
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(L[i], kE, 1e-5f) << i;
  }
}

TEST(Dispersion, SplitTracesEveryWavelengthOnItsOwnPath) {
  const Scene split = sphereScene(true, 24, 18, DispersionMode::Split), hero = sphereScene(true);
  const EmbreeScene gs(split), gh(hero);
  const WhittedIntegrator<8> is(split, gs), ih(hero, gh);
  // Through the centre every wavelength goes straight through: E at each.
  RayCounters rc;
  const auto w = SampledWavelengths<8>::sampleVisible(0.37f);
  const auto L = gt::li<8>(is, gt::ray({0, 0, -5}, {0, 0, 1}), w, &rc);
  EXPECT_EQ(rc.heroSplits, 1u);
  EXPECT_EQ(rc.refracted, 16u);  // in and out, for each of the 8 wavelengths
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(L[i], kE, 1e-5f) << i;
  // Off the centre the wavelengths part. Wavelength i of the split equals the hero mode's
  // estimate when that wavelength is the hero (the lanes rotated so that λ_i comes first), / N.
  // An emitter that varies with λ, close behind the sphere, makes the paths' differences count.
  Scene splitV = split, heroV = hero;
  splitV.materials[1].emission = heroV.materials[1].emission = Spectrum::table({360, 830}, {0.5f, 3.0f});
  splitV.shapes[1].corner = heroV.shapes[1].corner = {-50, -50, 1.5f};  // close: directions matter
  const EmbreeScene gsv(splitV), ghv(heroV);
  const WhittedIntegrator<8> isv(splitV, gsv), ihv(heroV, ghv);
  const Ray off = gt::ray({0, 0, -5}, {0.15f, 0.05f, 5});
  const float u = 0.37f;
  const auto Ls = gt::li<8>(isv, off, SampledWavelengths<8>::sampleUniform(u));
  for (int i = 0; i < 8; ++i) {
    const auto wi = SampledWavelengths<8>::sampleUniform(std::fmod(u + i / 8.0f, 1.0f));
    const auto Lh = gt::li<8>(ihv, off, wi);
    EXPECT_NEAR(Ls[i], Lh[0] / 8.0f, 1e-4f * Ls[i]) << i;  // float rounding of the rotated λ
  }
}

TEST(Dispersion, RendersCountSplitsOnlyForTheDispersiveGlass) {
  const Scene a = sphereScene(true), b = sphereScene(false);
  Renderer ra(a, options(WavelengthSampling::Visible, 4)), rb(b, options(WavelengthSampling::Visible, 4));
  ra.render();
  rb.render();
  EXPECT_GT(ra.stats().rays.heroSplits, 0u);
  EXPECT_EQ(rb.stats().rays.heroSplits, 0u);
  // The same rays are traced either way: splitting costs no rays, it costs colour noise.
  EXPECT_EQ(ra.stats().rays.secondary, rb.stats().rays.secondary);
}

TEST(Dispersion, EvenGridHeroesCoverTheRange) {
  // Through the centre of the dispersive sphere each sample brings N·E at its hero alone. With the
  // even grid the renderer rotates the lanes so that sample s's hero sits at
  //   λ_0 = 360 + 470·((s + ½)/S + k(s))/N nm,  k(s) the block of s mod N in the order
  //   c = (3, 4, 2, 5, 1, 6, 0, 7) for N = 8 (renderer.cpp),
  // and the pixel is (1/S)·Σ_s E·cmf(λ_0)·470 nm/∫ȳ: a quadrature over S heroes spread across the
  // whole range, which this reference evaluates independently with colorimetry.h's CIE tables
  // (the film uses its own 1 nm look-up table: agreement to 1e-4 relative covers its
  // interpolation).
  Scene s = sphereScene(true, 9, 9);
  s.camera.fovDeg = 10.0f;
  RenderOptions o = options(WavelengthSampling::Even, 32);
  o.pixelSampling = PixelSampling::Center;
  Renderer r(s, o);
  const Film f = r.render();
  const Imath::V3d got = f.pixelXyz(4, 4);
  Imath::V3d ref(0.0);
  const double yInt = cmfYIntegral(Observer::CIE1931_2deg);
  for (int smp = 0; smp < 32; ++smp) {
    static const int block[8] = {6, 4, 2, 0, 1, 3, 5, 7};  // k with c_k = s mod 8
    const double l = 360.0 + 470.0 * ((smp + 0.5) / 32.0 + block[smp % 8]) / 8.0;
    for (int a = 0; a < 3; ++a) ref[a] += kE * cmf(Observer::CIE1931_2deg, a)(static_cast<float>(l)) * 470.0 / yInt / 32.0;
  }
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(got[a], ref[a], 1e-4 * ref[1]) << a;
  // And that is the constant E to quadrature accuracy: Y of E = 2 within the 32-point rule's
  // error (ȳ sampled every 14.7 nm: < 1%).
  EXPECT_NEAR(got[1], kE, 0.01 * kE);
}

TEST(Dispersion, TurningTheSkipOffSplitsEveryRefractionWithTheSameExpectedImage) {
  // Constant glass, skip on: one path for all wavelengths. Skip off: every refraction keeps the
  // hero alone. Both estimate the same image; the difference of the two images' means must lie
  // within 4 standard errors of the per-pixel differences (a 4σ bound: a false failure once in
  // ~16 000 runs of independent noise; the seeds are fixed, so the outcome is deterministic).
  const SkipOnOff r = renderSkipOnOff(DispersionMode::Hero, 8);
  const Film &fa = r.a, &fb = r.b;
  double sum = 0, sum2 = 0, meanA = 0;
  const int n = fa.width() * fa.height();
  for (int y = 0; y < fa.height(); ++y)
    for (int x = 0; x < fa.width(); ++x) {
      const double d = fb.pixelXyz(x, y).y - fa.pixelXyz(x, y).y;
      sum += d;
      sum2 += d * d;
      meanA += fa.pixelXyz(x, y).y / n;
    }
  const double mean = sum / n, var = sum2 / n - mean * mean, se = std::sqrt(var / n);
  EXPECT_GT(var, 0.0);  // the split really changes the noise
  EXPECT_LT(std::fabs(mean), 4.0 * se) << "mean Y " << meanA << ", difference " << mean << " ± " << se;
}

TEST(Dispersion, SplitModeSkipSavesRaysWithTheSameImage) {
  // Split mode, constant glass: with the skip one path carries all 8 wavelengths through each
  // interface; without it every refraction splits into 8 single-wavelength paths along the same
  // direction. The same radiance at every wavelength (up to float rounding, 1e-5 relative), 8
  // times the refracted rays behind the first interface.
  const SkipOnOff r = renderSkipOnOff(DispersionMode::Split, 2);
  const Film &fa = r.a, &fb = r.b;
  EXPECT_GT(r.raysB.refracted, 4 * r.raysA.refracted);
  for (int y = 0; y < fa.height(); ++y)
    for (int x = 0; x < fa.width(); ++x)
      EXPECT_NEAR(fb.pixelXyz(x, y).y, fa.pixelXyz(x, y).y, 1e-5 * fa.pixelXyz(x, y).y + 1e-9) << x << "," << y;
}

// A branch that carries one wavelength (after a split, or the hero after a hero refraction) is
// traced by the model compiled for N = 1 (SkipOptions::oneLane). The reference scenes with
// dispersive glass, under both global models and both dispersion modes, with it on and off: the
// same image up to rounding (1e-5 of Y: the arithmetic is lane by lane, and the threshold test
// is scaled by N exactly, N a power of 2), the same rays, and fewer wavelengths shaded.
class OneLane : public ::testing::TestWithParam<std::tuple<const char*, GlobalAlgorithm, DispersionMode>> {};

TEST_P(OneLane, TracesTheSameTreeShadingFewerWavelengths) {
  const auto [file, algorithm, mode] = GetParam();
  Scene s = loadScene(std::string(SPECTRAL_SOURCE_DIR) + "/refscenes/" + file);
  s.camera.width = 40;
  s.camera.height = 30;
  s.render.algorithm = algorithm;
  s.render.dispersion = mode;
  RenderOptions on = options(WavelengthSampling::Visible, 2), off = on;
  on.wavelengths = off.wavelengths = 16;
  off.skip.oneLane = false;
  Renderer ra(s, on), rb(s, off);
  const Film a = ra.render(), b = rb.render();
  const RayCounters &ca = ra.stats().rays, &cb = rb.stats().rays;
  EXPECT_GT(ca.heroSplits, 0u);
  EXPECT_EQ(ca.heroSplits, cb.heroSplits);
  EXPECT_EQ(ca.secondary, cb.secondary);
  EXPECT_EQ(ca.shadow, cb.shadow);
  EXPECT_EQ(ca.shadingPoints, cb.shadingPoints);
  EXPECT_LT(ca.shadedWavelengths, cb.shadedWavelengths);
  double worst = 0.0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const Imath::V3d p = a.pixelXyz(x, y), q = b.pixelXyz(x, y);
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(p[c] - q[c]) / std::max(q.y, 1e-3));
    }
  EXPECT_LT(worst, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(
    DispersiveScenes, OneLane,
    ::testing::Combine(::testing::Values("dispersive_sphere.json", "prism.json"),
                       ::testing::Values(GlobalAlgorithm::Whitted, GlobalAlgorithm::Hall),
                       ::testing::Values(DispersionMode::Split, DispersionMode::Hero)),
    [](const auto& info) {
      std::string name = std::get<0>(info.param);
      name = name.substr(0, name.find('.'));
      return name + "_" + globalAlgorithmName(std::get<1>(info.param)) + "_" +
             (std::get<2>(info.param) == DispersionMode::Split ? "split" : "hero");
    });
