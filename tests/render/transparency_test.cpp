// Transparency without refraction against its formulas (spectral/models/README.md, "Transparency without refraction"):
//   interpolated I = (1 − k_t)·I_1 + k_t·I_2,  filtered I(λ) = I_1(λ) + k_t(λ)·I_2(λ),
//   screen door: each pixel shows I_1 or I_2, a fraction k_t of them I_2.
// A lit Lambert quad (the near surface) in front of an emitter (what lies behind). I_1 is the
// same scene rendered with the quad opaque, I_2 the scene without the quad: the emitter is not
// lit, so the quad's shadow on it changes nothing, and both are exact references for the blend.
// Wavelengths: the even grid, rays through pixel centres, so that each side is deterministic.
#include <gtest/gtest.h>

#include <cmath>

#include "global_test_util.h"
#include "spectral/models/transparency.h"
#include "spectral/render/renderer.h"

using namespace spectral;

namespace {

const Spectrum kKt = Spectrum::table({360, 500, 650, 830}, {0.2f, 0.7f, 0.4f, 0.6f});

Scene scene(TransparencyMode mode, bool withQuad, bool transmits, GlobalAlgorithm algo, float ktConst = -1.0f) {
  Scene s = gt::baseScene(64, 64);
  s.render.algorithm = algo;
  s.camera.fovDeg = 20.0f;
  Material q = build::lambert(Spectrum::table({360, 830}, {0.8f, 0.3f}), "pane");
  q.ka = Spectrum::constant(0.2f);
  q.ior = Ior::constant(1.5f);
  q.hasIor = true;
  if (transmits) {
    q.optics.setKt(ktConst >= 0.0f ? Spectrum::constant(ktConst) : kKt);
    q.optics.transparency = mode;
  }
  const int qm = build::addMaterial(s, q);
  const int em = build::addMaterial(s, build::emitter(Spectrum::table({360, 830}, {0.5f, 1.5f})));
  if (withQuad) s.shapes.push_back(build::quad({-10, -10, 0}, {0, 20, 0}, {20, 0, 0}, qm));  // faces −z, the camera
  s.shapes.push_back(build::quad({-50, -50, 5}, {0, 100, 0}, {100, 0, 0}, em));
  s.lights = {build::ambientLight(Spectrum::constant(0.1f)), build::pointLight({1, 2, -4}, Spectrum::constant(8.0f))};
  return s;
}

template <class Make>
void forPixels(GlobalAlgorithm algo, TransparencyMode mode, Make&& check) {
  const Scene both = scene(mode, true, true, algo), near = scene(mode, true, false, algo), far = scene(mode, false, false, algo);
  const EmbreeScene gb(both), gn(near), gf(far);
  auto ib = makeGlobalIntegrator<8>(both, gb, {});
  ASSERT_TRUE(ib);
  const WhittedIntegrator<8> in(near, gn), inf(far, gf);
  const auto w = SampledWavelengths<8>::even(0.5f);
  for (float x : {-0.3f, 0.0f, 0.25f})
    for (float y : {-0.2f, 0.1f}) {
      const Ray r = gt::ray({0, 0, -5}, {x, y, 5});
      const auto I = gt::li<8>(*ib, r, w);
      // The pane has k_s = 0: Whitted's shading of the opaque pane is its Lambert local model,
      // I_1 for both algorithms.
      const auto I1 = gt::li<8>(in, r, w);
      const auto I2 = gt::li<8>(inf, r, w);
      check(w, I, I1, I2);
    }
}

}  // namespace

TEST(Transparency, FormulasOfTheModels) {
  SampledSpectrum<4> I1(std::array<float, 4>{1, 2, 3, 4}), I2(std::array<float, 4>{8, 6, 4, 2});
  const auto a = interpolatedTransparency(0.25f, I1, I2);
  const auto f = filteredTransparency(SampledSpectrum<4>(std::array<float, 4>{0.5f, 0.0f, 1.0f, 0.25f}), I1, I2);
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(a[i], 0.75f * I1[i] + 0.25f * I2[i]);
  EXPECT_FLOAT_EQ(f[0], 5.0f);
  EXPECT_FLOAT_EQ(f[1], 2.0f);
  EXPECT_FLOAT_EQ(f[2], 7.0f);
  EXPECT_FLOAT_EQ(f[3], 4.5f);
}

TEST(Transparency, BayerMaskIsAPermutationAndHasDensityKt) {
  std::array<int, 64> seen{};
  for (std::uint32_t y = 0; y < 8; ++y)
    for (std::uint32_t x = 0; x < 8; ++x) ++seen[static_cast<size_t>(bayerIndex8(x, y))];
  for (int c : seen) EXPECT_EQ(c, 1);
  // The classic 2 × 2 corner of the recursive construction: [0 32; 48 16] at this size.
  EXPECT_EQ(bayerIndex8(0, 0), 0);
  EXPECT_EQ(bayerIndex8(1, 0), 32);
  EXPECT_EQ(bayerIndex8(0, 1), 48);
  EXPECT_EQ(bayerIndex8(1, 1), 16);
  for (int k = 0; k <= 64; ++k) {
    const float kt = static_cast<float>(k) / 64.0f;
    int behind = 0;
    for (std::uint32_t y = 0; y < 8; ++y)
      for (std::uint32_t x = 0; x < 8; ++x) behind += screenDoorShowsBehind(kt, x, y);
    EXPECT_EQ(behind, k);
  }
}

TEST(Transparency, InterpolatedBlendsWithTheScalarKt) {
  for (auto algo : {GlobalAlgorithm::Local, GlobalAlgorithm::Whitted}) {
    const float ktMean = scene(TransparencyMode::Interpolated, true, true, algo).materials[0].optics.ktMean;
    forPixels(algo, TransparencyMode::Interpolated, [&](const auto&, const auto& I, const auto& I1, const auto& I2) {
      for (int i = 0; i < 8; ++i) {
        EXPECT_GT(I1[i], 0.0f);
        EXPECT_NEAR(I[i], (1 - ktMean) * I1[i] + ktMean * I2[i], 1e-5f * I2[i]);
      }
    });
  }
}

TEST(Transparency, FilteredAddsKtOfLambdaTimesWhatIsBehind) {
  for (auto algo : {GlobalAlgorithm::Local, GlobalAlgorithm::Whitted}) {
    forPixels(algo, TransparencyMode::Filtered, [&](const auto& w, const auto& I, const auto& I1, const auto& I2) {
      for (int i = 0; i < 8; ++i) EXPECT_NEAR(I[i], I1[i] + kKt(w.lambda[i]) * I2[i], 1e-5f * I2[i]);
    });
  }
}

TEST(Transparency, ScreenDoorShowsEitherSurfaceWithDensityKt) {
  // 64 × 64 pixels all on the pane: a fraction round(64·k_t)/64 of every 8 × 8 block shows what
  // is behind, each pixel exactly I_1 or I_2.
  const float kt = 0.375f;  // 24/64
  auto render = [&](bool withQuad, bool transmits) {
    const Scene s = scene(TransparencyMode::ScreenDoor, withQuad, transmits, GlobalAlgorithm::Local, kt);
    RenderOptions o;
    o.wavelengths = 8;
    o.spp = 1;
    o.sampling = WavelengthSampling::Even;
    o.pixelSampling = PixelSampling::Center;
    o.progress = false;
    Renderer r(s, o);
    return r.render();
  };
  const Film both = render(true, true), nearOnly = render(true, false), farOnly = render(false, false);
  int behind = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const Imath::V3d v = both.pixelXyz(x, y), a = nearOnly.pixelXyz(x, y), b = farOnly.pixelXyz(x, y);
      const bool isFar = (v - b).length() <= 1e-6 * b.length(), isNear = (v - a).length() <= 1e-6 * a.length();
      EXPECT_TRUE(isFar != isNear) << x << "," << y;
      behind += isFar;
      EXPECT_EQ(isFar, screenDoorShowsBehind(kt, static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y)));
    }
  EXPECT_EQ(behind, 64 * 64 * 24 / 64);
}

TEST(Transparency, LocalTransmissionHighlightIsKtCosPOfTV) {
  // The local algorithm on a transmitting pane (k_t(λ), p = 8, n = 1.5, nothing else) lit from
  // behind by a point light: L = k_t(λ)·cos^p(φ)·I·f(r), cos φ = T·V, T the refracted viewing
  // direction (Snell, written out here in double), V the unit vector to the light.
  Scene s = gt::baseScene();
  s.render.algorithm = GlobalAlgorithm::Local;
  Material q = build::lambert(Spectrum::constant(0.0f), "pane");
  q.ior = Ior::constant(1.5f);
  q.hasIor = true;
  q.optics.setKt(kKt);
  q.optics.p = 8.0f;
  build::addMaterial(s, q);
  s.shapes.push_back(build::quad({-10, -10, 0}, {0, 20, 0}, {20, 0, 0}, 0));
  s.lights = {build::pointLight({0.4f, 0.3f, 3.0f}, Spectrum::constant(5.0f), {0.1f, 0.0f, 1.0f})};
  const EmbreeScene geo(s);
  auto integ = makeGlobalIntegrator<8>(s, geo, {});
  const auto w = SampledWavelengths<8>::even(0.5f);
  for (float x : {0.0f, 0.2f, -0.3f}) {
    const Imath::V3f dir = Imath::V3f(x, 0.1f, 5.0f).normalized();
    const auto L = gt::li<8>(*integ, gt::ray({0, 0, -5}, dir), w);
    // Hit on z = 0; A = −dir, N = (0, 0, −1) on the viewer's side.
    const double t = 5.0 / dir.z, Px = dir.x * t, Py = dir.y * t;
    const double eta = 1.0 / 1.5, cosI = dir.z;  // A·N = dir.z
    const double cosT = std::sqrt(1 - eta * eta * (1 - cosI * cosI));
    // T = −eta·A + (eta·cosI − cosT)·N with A = −dir, N = (0, 0, −1).
    const double Tx = eta * dir.x, Ty = eta * dir.y, Tz = eta * dir.z - (eta * cosI - cosT);
    const double Vx = 0.4 - Px, Vy = 0.3 - Py, Vz = 3.0, r = std::sqrt(Vx * Vx + Vy * Vy + Vz * Vz);
    const double cosPhi = (Tx * Vx + Ty * Vy + Tz * Vz) / r;
    const double f = 1.0 / (0.1 * r * r + 1.0);
    for (int i = 0; i < 8; ++i)
      EXPECT_NEAR(L[i], kKt(w.lambda[i]) * std::pow(cosPhi, 8.0) * 5.0 * f, 1e-5) << x << " λ " << w.lambda[i];
  }
}
