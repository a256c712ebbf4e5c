// The path tracer (spectral/render/path_integrator.h) against closed forms other than the
// furnace (path_furnace_test.cpp), its scene checks, and stress geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "path_test_util.h"
#include "spectral/render/camera.h"
#include "spectral/render/embree_scene.h"
#include "spectral/render/path_integrator.h"
#include "spectral/scene/scene_error.h"
#include "spectral/scene/scene_loader.h"

using namespace spectral;
using namespace spectral::test;

namespace {

// Float geometry against double (hit point, r, cos θ): a few ulp of the coordinates, relative.
constexpr double kRelTol = 2e-5;

Spectrum kdSpectrum() { return Spectrum::table({380, 500, 600, 780}, {0.2f, 0.7f, 0.4f, 0.9f}); }

}  // namespace

TEST(PathClosedForm, LambertPlaneUnderPointLightAtOneBounce) {
  // L = ρ(λ)·I(λ)·cos θ/(π·r²) with f(r) = 1/r² (attenuation [1, 0, 0]) and max_depth 1: the
  // only path is camera → plane → light, deterministic (no area source, nothing to sample).
  Scene s = build::planeFromAbove(kdSpectrum(), 20, 16);
  const Vec3 lp{0.7f, 2.5f, -0.4f};
  const Light pt = build::pointLight(lp, Spectrum::blackbody(3000).scaled(2e-6f), {1.0f, 0.0f, 0.0f});
  s.lights = {build::ambientLight(Spectrum::constant(5.0f)), pt};  // ambient: not physical, ignored
  s.render.algorithm = GlobalAlgorithm::Path;
  s.render.maxDepth = 1;
  const EmbreeScene geo(s);
  const PathIntegrator<8> integ(s, geo);
  const PinholeCamera cam(s.camera);
  const auto w = SampledWavelengths<8>::sampleVisible(0.37f);
  for (int y = 0; y < s.camera.height; ++y)
    for (int x = 0; x < s.camera.width; ++x) {
      const Ray ray = cam.generateRay(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
      Hit hit;
      ASSERT_TRUE(geo.intersect(ray, hit));
      Sampler smp(7, static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), 0);
      RayCounters rc;
      const auto L = integ.Li(ray, w, smp, rc);
      const double dx = lp.x - hit.P.x, dy = lp.y - hit.P.y, dz = lp.z - hit.P.z;
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double cosTheta = dy / std::sqrt(r2);
      for (int i = 0; i < 8; ++i) {
        const double expected = kdSpectrum()(w.lambda[i]) * pt.intensity(w.lambda[i]) * cosTheta / (std::numbers::pi * r2);
        EXPECT_NEAR(L[i], expected, kRelTol * expected) << "pixel " << x << "," << y;
      }
    }
}

TEST(PathClosedForm, DirectLightOfAnAreaLightIsTheLocalLambertOverPi) {
  // One bounce under a quad area light with its emitting stand-in quad: the physical radiance
  // ρ·E/π is the lecture's Lambert k_d·E divided by π (FORMAT.md, "Physical units"), and the
  // lamp is counted once (NEE and the stand-in hit combined by MIS). Compared over the image:
  // the two means within 3 standard errors of their difference (both renders report theirs).
  Scene s = build::planeFromAbove(kdSpectrum(), 16, 16, 1.5f, 70.0f);  // below the lamp: it never sees it
  const Vec3 corner{-0.6f, 2.0f, -0.5f}, e1{1.2f, 0.0f, 0.0f}, e2{0.0f, 0.0f, 1.0f};  // emits −y
  s.lights = {build::quadAreaLight(corner, e1, e2, Spectrum::blackbody(4000).scaled(1e-6f), 64)};
  Material panel = build::emitter(s.lights[0].intensity.scaled(std::numbers::inv_pi_v<float>), "panel");
  const int pm = build::addMaterial(s, panel);
  s.shapes.push_back(build::quad(corner, e1, e2, pm, "panel"));  // behind the camera
  s.render.maxDepth = 1;
  Scene local = s;
  local.render.algorithm = GlobalAlgorithm::Local;
  s.render.algorithm = GlobalAlgorithm::Path;
  const PathRender p = renderWithErrors(s, 256, 1);
  const PathRender l = renderWithErrors(local, 16, 1);
  for (int c = 0; c < 3; ++c) {
    const PooledMean a = pooled(p, c), b = pooled(l, c);
    const double expected = b.mean / std::numbers::pi;
    EXPECT_GT(a.mean, 0.0);
    EXPECT_NEAR(a.mean, expected, 3.0 * std::hypot(a.sigma, b.sigma / std::numbers::pi)) << "channel " << c;
    // Counting the lamp twice would double it: far outside.
    EXPECT_LT(a.mean, 1.5 * expected);
  }
}

TEST(PathClosedForm, ReflectanceAboveOneIsASceneError) {
  const std::string text = R"({
  "camera": {"position": [0, 1, -4], "look_at": [0, 0, 0], "resolution": [8, 8]},
  "materials": {"bright": {"model": "lambert", "kd": {"samples": [[400, 0.5], [600, 1.2], [700, 0.5]]}}},
  "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "bright"}],
  "render": {"algorithm": "path"}
})";
  try {
    (void)parseScene(text, "bright.json");
    FAIL() << "k_d > 1 was accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "bright.json");
    EXPECT_EQ(e.jsonPath(), "/materials/bright/kd");
    EXPECT_NE(e.message().find("'bright'"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("at most 1"), std::string::npos) << e.message();
    EXPECT_GT(e.line(), 0);
  }
  // The same material is fine for the local models (their k_d is a coefficient).
  std::string localText = text;
  localText.replace(localText.find("\"path\""), 6, "\"local\"");
  EXPECT_NO_THROW((void)parseScene(localText, "bright.json"));
}

TEST(PathClosedForm, ReferencePresetSetsWhatTheBlockDoesNotGive) {
  const std::string base = R"({"camera": {"resolution": [4, 4]}, "render": {"algorithm": "path", "path": {"preset": "reference"}%s}})";
  auto with = [&](const std::string& extra) {
    std::string t = base;
    t.replace(t.find("%s"), 2, extra);
    return parseScene(t, "p.json");
  };
  const Scene a = with("");
  EXPECT_EQ(a.render.spp, kPathReferenceSpp);
  EXPECT_EQ(a.render.maxDepth, kPathReferenceMaxDepth);
  EXPECT_EQ(a.render.wavelengths, kPathReferenceWavelengths);
  EXPECT_EQ(a.render.path.rouletteDepth, kPathReferenceRouletteDepth);
  const Scene b = with(R"(, "spp": 32, "max_depth": 7)");
  EXPECT_EQ(b.render.spp, 32);
  EXPECT_EQ(b.render.maxDepth, 7);
  EXPECT_THROW((void)parseScene(R"({"render": {"algorithm": "path", "path": {"preset": "fast"}}})", "p.json"), SceneError);
}

TEST(PathStress, SliverTrianglesAndAnEmitterOnAPatchBoundaryStayFiniteAndNonNegative) {
  // A floor of needle-thin triangles (aspect ratio 2·10³) fanned from one vertex, an emitting
  // quad lying on the floor (coplanar with it) whose edge touches the back wall, a sliver emitter mesh,
  // all inside a box open to the camera: every sample must be finite and ≥ 0 at every λ.
  Scene s;
  s.camera = build::camera({0, 1, -3}, {0, 0.5f, 0}, 12, 12, 60.0f);
  const int white = build::addMaterial(s, build::lambert(Spectrum::constant(0.8f), "white"));
  const int lamp = build::addMaterial(s, build::emitter(Spectrum::blackbody(5000).scaled(1e-6f), "lamp"));
  Shape fan;
  fan.type = fan.sourceType = ShapeType::Mesh;
  fan.material = white;
  fan.name = "fan";
  fan.positions.push_back({-1, 0, 1});
  const int n = 2000;
  for (int i = 0; i <= n; ++i) fan.positions.push_back({-1.0f + 2.0f * static_cast<float>(i) / n, 0.0f, -1.0f});
  for (int i = 0; i < n; ++i) fan.triangles.push_back({0, i + 2, i + 1});  // counter-clockwise from +y
  fan.positions.push_back({1, 0, 1});
  fan.positions.push_back({1, 0, 1.00001f});
  fan.triangles.push_back({0, n + 2, n + 3});  // a sliver of area ~1e-5
  s.shapes.push_back(fan);
  s.shapes.push_back(build::quad({-1, 0, 1}, {0, 2, 0}, {2, 0, 0}, white, "back"));        // faces −z
  s.shapes.push_back(build::quad({-1, 0, -1}, {0, 2, 0}, {0, 0, 2}, white, "left"));       // faces +x
  s.shapes.push_back(build::quad({-0.5f, 0, 1}, {1, 0, 0}, {0, 0, -0.5f}, lamp, "lamp"));  // on the floor, at the back wall, faces +y
  Shape sliverLamp;
  sliverLamp.type = sliverLamp.sourceType = ShapeType::Mesh;
  sliverLamp.material = lamp;
  sliverLamp.name = "sliver_lamp";
  sliverLamp.positions = {{-0.9f, 1.5f, 0.0f}, {0.9f, 1.5f, 0.0f}, {0.9f, 1.5f, 0.00002f}};
  sliverLamp.triangles = {{0, 1, 2}};  // faces −y
  s.shapes.push_back(sliverLamp);
  s.render.algorithm = GlobalAlgorithm::Path;
  s.render.maxDepth = 20;
  const EmbreeScene geo(s);
  const PathIntegrator<8> integ(s, geo);
  ASSERT_EQ(integ.emitters().all().size(), 2u);
  const PinholeCamera cam(s.camera);
  int nonzero = 0;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 12; ++x)
      for (std::uint32_t k = 0; k < 16; ++k) {
        Sampler smp(3, static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), k);
        smp.setDimension(kSamplerDimPixel);
        const auto j = smp.get2D();
        const Ray ray = cam.generateRay(static_cast<float>(x) + j[0], static_cast<float>(y) + j[1]);
        const auto w = SampledWavelengths<8>::sampleVisible((static_cast<float>(k) + 0.5f) / 16.0f);
        smp.setDimension(kSamplerDimIntegrator);
        RayCounters rc;
        const auto L = integ.Li(ray, w, smp, rc);
        for (int i = 0; i < 8; ++i) {
          ASSERT_TRUE(std::isfinite(L[i])) << x << "," << y << " sample " << k;
          ASSERT_GE(L[i], 0.0f) << x << "," << y << " sample " << k;
        }
        nonzero += L.maxValue() > 0.0f;
      }
  EXPECT_GT(nonzero, 12 * 12 * 16 / 8);  // the scene is lit (a third of the view is the open background)
  const PathRender r = renderWithErrors(s, 8, 2);
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 12; ++x) {
      const Imath::V3d v = r.film.pixelXyz(x, y), e = r.errors->standardError(x, y);
      for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(std::isfinite(v[c]) && std::isfinite(e[c]));
        EXPECT_GE(e[c], 0.0);
      }
      EXPECT_GE(v.y, 0.0);
    }
}
