// Each skip of scene_analysis.h shown on a render: the same image (within rounding, or within
// the cut-off's stated bound), less work counted in RayCounters.
#include <gtest/gtest.h>

#include <cmath>

#include "spectral/color/colorimetry.h"
#include "spectral/color/ior_catalog.h"
#include "spectral/render/camera.h"
#include "spectral/render/embree_scene.h"
#include "spectral/render/renderer.h"
#include "spectral/render/scene_analysis.h"
#include "tests/support/scene_builder.h"

using namespace spectral;

namespace {

struct Result {
  Film film;
  RayCounters rays;
};

Result render(const Scene& s, const SkipOptions& skip, int wavelengths = 8) {
  RenderOptions o;
  o.progress = false;
  o.spp = 2;
  o.wavelengths = wavelengths;
  o.threads = 2;
  o.skip = skip;
  Renderer r(s, o);
  Film f = r.render();
  return {std::move(f), r.stats().rays};
}

// The largest difference of Y between two films, relative to the brighter image's peak Y.
double maxRelativeDifference(const Film& a, const Film& b) {
  double peak = 0.0, diff = 0.0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const auto pa = a.pixelXyz(x, y), pb = b.pixelXyz(x, y);
      peak = std::max({peak, pa.y, pb.y});
      diff = std::max({diff, std::fabs(pa.x - pb.x), std::fabs(pa.y - pb.y), std::fabs(pa.z - pb.z)});
    }
  return peak > 0.0 ? diff / peak : diff;
}

// spp samples at every pixel centre, wavelengths drawn by `sampling`, on 2 threads.
Film renderCentres(const Scene& s, const SkipOptions& skip, int spp, WavelengthSampling sampling) {
  RenderOptions o;
  o.progress = false;
  o.spp = spp;
  o.threads = 2;
  o.skip = skip;
  o.pixelSampling = PixelSampling::Center;
  o.sampling = sampling;
  Renderer r(s, o);
  return r.render();
}

SkipOptions none() {
  SkipOptions s;
  s.cullLights = s.fog = s.reduceWavelengths = false;
  return s;
}

// A spectral scene (not separable): a phong sphere on a plane, a narrow spot and a light below.
Scene spotScene() {
  Scene s = build::planeFromAbove(Spectrum::table({400, 700}, {0.8f, 0.3f}), 40, 30, 5.0f, 60.0f);
  s.materials[0].model = PhongModel{};
  s.materials[0].ks = Spectrum::constant(0.3f);
  s.materials[0].m = 30;
  s.shapes.push_back(build::sphere({0.5f, 0.5f, 0.3f}, 0.5f, 0));
  s.lights = {build::spotLight({0, 3, 0}, {0, -1, 0}, 15, 2, Spectrum::blackbody(3500).scaled(1e-3f)),  // peak ≈ 2
              // under the plane: reaches nothing the camera sees on the plane
              build::pointLight({0, -2, 0}, Spectrum::constant(1.0f))};
  return s;
}

}  // namespace

TEST(Skip, LightsThatCannotReachGetNoShadowRay) {
  const Scene s = spotScene();
  SkipOptions on = none(), off = none();
  on.cullLights = true;
  const Result a = render(s, on), b = render(s, off);
  EXPECT_EQ(maxRelativeDifference(a.film, b.film), 0.0);  // the skipped rays contributed nothing
  EXPECT_LT(a.rays.shadow * 3, b.rays.shadow);            // most samples are outside the cone or below
  EXPECT_GT(a.rays.shadowSkipped, 0u);
  EXPECT_EQ(b.rays.shadowSkipped, 0u);
  EXPECT_EQ(a.rays.shadow + a.rays.shadowSkipped, b.rays.shadow);
}

TEST(Skip, FaintLightsBelowTheCutOff) {
  Scene s = spotScene();
  s.lights[0].as<SpotLight>()->angleDeg = 80;
  s.lights.push_back(build::pointLight({30, 4, 0}, Spectrum::constant(1.0f), {1.0f, 0.0f, 0.0f}));  // 1/r²: about 1e-3 on the plane
  const Result exact = render(s, none());
  s.render.lightCutoff = 2e-3f;
  SkipOptions on = none();
  on.cullLights = true;
  const Result cut = render(s, on);
  EXPECT_LT(cut.rays.shadow, exact.rays.shadow);
  // The bound: each dropped light sample brings at most cutoff·(max k_d + max k_s) = 2e-3·1.1
  // of radiance, and two lights can drop at a point (the far one, the spot's fringe). The film's
  // Y of a radiance bounded by c stays below 3c for the hero-wavelength estimate (ȳ/(∫ȳ·pdf) of
  // the visible density peaks at about 2.4, near 555 nm): 3 × 2 × 2e-3 × 1.1.
  double maxDiff = 0.0;
  for (int y = 0; y < exact.film.height(); ++y)
    for (int x = 0; x < exact.film.width(); ++x)
      maxDiff = std::max(maxDiff, std::fabs(exact.film.pixelXyz(x, y).y - cut.film.pixelXyz(x, y).y));
  EXPECT_GT(maxDiff, 0.0);
  EXPECT_LT(maxDiff, 3.0 * 2 * 2e-3 * 1.1);
}

TEST(Skip, FogThatChangesNothingCostsNothing) {
  Scene s = spotScene();
  Fog f;
  f.color = Spectrum::constant(0.5f);
  f.nearDistance = 1;
  f.farDistance = 10;
  f.kMin = f.kMax = 1.0f;  // k ≡ 1
  s.fog = f;
  SkipOptions on = none(), off = none();
  on.fog = true;
  const Result a = render(s, on), b = render(s, off);
  EXPECT_EQ(maxRelativeDifference(a.film, b.film), 0.0);
  EXPECT_EQ(a.rays.fogBlends, 0u);
  EXPECT_EQ(b.rays.fogBlends, b.rays.camera);  // one blend per camera ray
  EXPECT_FALSE(analyseScene(s).fogActive);
  // Real fog is blended whatever the skip says, and changes the image.
  s.fog->kMin = 0.0f;
  const Result c = render(s, on);
  EXPECT_EQ(c.rays.fogBlends, c.rays.camera);
  EXPECT_GT(maxRelativeDifference(a.film, c.film), 0.05);
}

TEST(Skip, SeparableScenesAreShadedAtOneWavelength) {
  // Grey materials, every light a multiple of one blackbody, fog of the same colour: separable.
  Scene s = spotScene();
  s.materials[0].kd = Spectrum::constant(0.6f);
  s.lights[1].intensity = Spectrum::blackbody(3500).scaled(3e-4f);
  s.lights.push_back(build::ambientLight(Spectrum::blackbody(3500).scaled(1e-5f)));
  Fog f;
  f.color = Spectrum::blackbody(3500).scaled(2e-5f);
  f.nearDistance = 3;
  f.farDistance = 8;
  s.fog = f;
  const SceneAnalysis an = analyseScene(s);
  ASSERT_TRUE(an.separable) << an.notSeparable;
  // The reduced render gives every sample its exact colour L₁·∫S·cmf dλ: each lit pixel has
  // the blackbody's chromaticity (from the independent colorimetry code; 1e-5 is float
  // accumulation), and the image's total luminance is what the N-wavelength estimate of the
  // full render gives within its noise (2 spp: a few tenths of a per cent over the image, 1 %
  // is the bound).
  const Imath::V3d bb = emissionToXyz(Spectrum::blackbody(3500));
  const double bx = bb.x / (bb.x + bb.y + bb.z), by = bb.y / (bb.x + bb.y + bb.z);
  for (int N : {4, 16}) {
    SkipOptions on = none(), off = none();
    on.reduceWavelengths = true;
    const Result a = render(s, on, N), b = render(s, off, N);
    double ya = 0.0, yb = 0.0;
    int lit = 0;
    for (int y = 0; y < a.film.height(); ++y)
      for (int x = 0; x < a.film.width(); ++x) {
        const Imath::V3d p = a.film.pixelXyz(x, y);
        ya += p.y;
        yb += b.film.pixelXyz(x, y).y;
        if (p.y <= 0.0) continue;
        ++lit;
        EXPECT_NEAR(p.x / (p.x + p.y + p.z), bx, 1e-5) << x << "," << y << " N = " << N;
        EXPECT_NEAR(p.y / (p.x + p.y + p.z), by, 1e-5) << x << "," << y << " N = " << N;
      }
    EXPECT_GT(lit, a.film.width() * a.film.height() / 4);
    EXPECT_NEAR(ya / yb, 1.0, 0.01) << "N = " << N;
    EXPECT_EQ(a.rays.shadingPoints, b.rays.shadingPoints);
    EXPECT_EQ(a.rays.shadedWavelengths, a.rays.shadingPoints);      // 1 per point
    EXPECT_EQ(b.rays.shadedWavelengths, b.rays.shadingPoints * N);  // N per point
  }
  // One spectral reflectance is enough to keep all N.
  Scene t = s;
  t.materials[0].ks = Spectrum::table({400, 700}, {0.1f, 0.5f});
  const SceneAnalysis at = analyseScene(t);
  EXPECT_FALSE(at.separable);
  EXPECT_NE(at.notSeparable.find("k_s"), std::string::npos) << at.notSeparable;
  SkipOptions on = none();
  on.reduceWavelengths = true;
  const Result c = render(t, on, 8);
  EXPECT_EQ(c.rays.shadedWavelengths, c.rays.shadingPoints * 8);
}

namespace {

// A spectral sphere on a grey floor, every light a multiple of one blackbody: not separable, but
// the floor's samples are (scene_analysis.h, the per-surface reduction).
Scene greyFloorScene() {
  Scene s = build::sphereOnPlane(40, 30);
  s.lights[0].intensity = Spectrum::blackbody(3200).scaled(2e-5f);
  return s;
}

}  // namespace

TEST(Skip, SurfaceReductionFindsTheGreySurfaces) {
  const Scene s = greyFloorScene();
  std::string why;
  const auto r = surfaceReduction(s, &why);
  ASSERT_TRUE(r) << why;
  EXPECT_EQ(r->flatShape, (std::vector<char>{0, 1}));  // the sphere's red table, the floor's constants
  EXPECT_EQ(r->flatMaterials, (std::vector<std::string>{"floor"}));
  EXPECT_FALSE(analyseScene(s).separable);
  EXPECT_NE(formatAnalysis(s, analyseScene(s)).find("where a camera ray meets floor"), std::string::npos);
  // Under Whitted's model the floor (k_s = 0) ends the tree too; the sphere (k_s 0.3) reflects.
  Scene whitted = s;
  whitted.render.algorithm = GlobalAlgorithm::Whitted;
  const auto w = surfaceReduction(whitted, &why);
  ASSERT_TRUE(w) << why;
  EXPECT_EQ(w->flatShape, (std::vector<char>{0, 1}));
  // A grey floor that reflects is not shaded from itself alone.
  whitted.materials[1].ks = Spectrum::constant(0.2f);
  EXPECT_FALSE(surfaceReduction(whitted, &why));
  EXPECT_NE(why.find("ends the ray tree"), std::string::npos) << why;
  // Not when a pixel's light comes from more than one surface, or the emission has two shapes.
  Scene path = s;
  path.render.algorithm = GlobalAlgorithm::Path;
  EXPECT_FALSE(surfaceReduction(path, &why));
  EXPECT_NE(why.find("gathers a pixel's light"), std::string::npos) << why;
  Scene twoShapes = s;
  twoShapes.lights[0].intensity = Spectrum::constant(0.05f);
  EXPECT_FALSE(surfaceReduction(twoShapes, &why));
  EXPECT_NE(why.find("not a multiple"), std::string::npos) << why;
}

TEST(Skip, SurfacesWithConstantReflectancesGetTheirExactColour) {
  const Scene s = greyFloorScene();
  const Imath::V3d bb = emissionToXyz(Spectrum::blackbody(3200));
  const double bx = bb.x / (bb.x + bb.y + bb.z), by = bb.y / (bb.x + bb.y + bb.z);
  SkipOptions on = none(), off = none();
  on.reduceWavelengths = true;
  const Result a = render(s, on), b = render(s, off);
  // Floor pixels far below the sphere's silhouette and shadow see only the floor: with the
  // reduction each has the blackbody's chromaticity (independent colorimetry code; 1e-5 is float
  // accumulation); without it, the 16 sampled wavelengths of 2 spp miss it by far more.
  double worstOff = 0.0;
  for (int y = 26; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      const Imath::V3d p = a.film.pixelXyz(x, y), q = b.film.pixelXyz(x, y);
      ASSERT_GT(p.y, 0.0);
      EXPECT_NEAR(p.x / (p.x + p.y + p.z), bx, 1e-5) << x << "," << y;
      EXPECT_NEAR(p.y / (p.x + p.y + p.z), by, 1e-5) << x << "," << y;
      worstOff = std::max(worstOff, std::fabs(q.x / (q.x + q.y + q.z) - bx));
    }
  EXPECT_GT(worstOff, 1e-3);
  // The rest of the image is the same estimate: the sphere's pixels shade all 8 wavelengths
  // with the same samples, so the two images agree there to rounding, and over the whole image
  // the luminance agrees within the full render's noise (2 spp; 1 % is the bound, as above).
  double ya = 0.0, yb = 0.0;
  for (int y = 0; y < a.film.height(); ++y)
    for (int x = 0; x < a.film.width(); ++x) ya += a.film.pixelXyz(x, y).y, yb += b.film.pixelXyz(x, y).y;
  EXPECT_NEAR(ya / yb, 1.0, 0.01);
  const Imath::V3d c = a.film.pixelXyz(20, 12), d = b.film.pixelXyz(20, 12);  // the sphere's middle
  EXPECT_NEAR(c.y, d.y, 1e-5 * d.y);
  EXPECT_NEAR(c.x, d.x, 1e-5 * d.x);
  EXPECT_LT(a.rays.shadedWavelengths, b.rays.shadedWavelengths);  // the floor shaded at 1 wavelength
  EXPECT_EQ(a.rays.shadingPoints, b.rays.shadingPoints);
}

// Fog whose colour is not a multiple of the light's spectrum (a bluish 9000 K blackbody against
// the 3200 K light): the per-surface reduction blends it into the floor's exact colour. At the
// pixel centres, 2 samples with the reduction give what 256 evenly spaced samples of all 8
// wavelengths converge to; without it 2 samples miss by far more; camera rays that meet nothing
// are exactly (1 − k_min)·∫I_N·cmf.
TEST(Skip, FogIsBlendedIntoTheExactColourOfFlatSurfaces) {
  Scene s = greyFloorScene();
  Fog fog;
  fog.color = Spectrum::blackbody(9000).scaled(3e-6f);
  fog.nearDistance = 2.0f;
  fog.farDistance = 12.0f;
  fog.kMin = 0.3f;
  fog.kMax = 1.0f;
  s.fog = fog;
  std::string why;
  const auto red = surfaceReduction(s, &why);
  ASSERT_TRUE(red) << why;
  ASSERT_TRUE(red->fog);
  EXPECT_FALSE(red->scene.fog);  // the reduced scene is shaded without it
  auto centres = [&](const SkipOptions& skip, int spp, WavelengthSampling sampling) {
    return renderCentres(s, skip, spp, sampling);
  };
  SkipOptions on = none();
  on.reduceWavelengths = true;
  const Film a = centres(on, 2, WavelengthSampling::Visible), b = centres(none(), 2, WavelengthSampling::Visible),
             ref = centres(none(), 256, WavelengthSampling::Even);
  const Imath::V3d sky = emissionToXyz(fog.color) * (1.0 - fog.kMin);
  const PinholeCamera cam(s.camera);
  const EmbreeScene geo(s);
  int skyPixels = 0, floorPixels = 0;
  double worstOn = 0.0, worstOff = 0.0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      Hit h;
      const bool hit = geo.intersect(cam.generateRay(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f), h);
      const Imath::V3d p = a.pixelXyz(x, y), q = b.pixelXyz(x, y), r = ref.pixelXyz(x, y);
      if (!hit) {
        ++skyPixels;
        // 1e-4: the film's 1 nm CMF table (CmfLookup::integral) against colorimetry's own
        // integration of the same spectrum, which differ by 2e-5 of Y here.
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], sky[c], 1e-4 * sky.y) << x << "," << y;
      } else if (h.shape == 1) {  // the floor
        ++floorPixels;
        for (int c = 0; c < 3; ++c) {
          worstOn = std::max(worstOn, std::fabs(p[c] - r[c]) / r.y);
          worstOff = std::max(worstOff, std::fabs(q[c] - r[c]) / r.y);
        }
      }
    }
  EXPECT_GT(floorPixels, 100);
  EXPECT_GT(skyPixels, 0) << "the camera must see past the scene";
  // 2048 evenly spaced wavelengths of a smooth integrand: the reference is good to ~1e-4; the
  // exact colours agree with it within 1e-3 of the pixel's Y, the 2-sample estimate misses by 10×.
  EXPECT_LT(worstOn, 1e-3);
  EXPECT_GT(worstOff, 1e-2);
}

// Whitted's and Hall's trees end at a grey floor with k_s = 0: beside a dispersive glass sphere
// (split into one path per wavelength, so the scene is not separable), the floor's samples are
// L₁·S(λ) and get their exact colour. At the pixel centres, 2 samples with the reduction give
// what 256 evenly spaced samples of all 8 wavelengths converge to, within 1e-3 of Y (the
// fog test's bound, above); without it they miss by more than 1e-2; the glass's own pixels are
// the same estimate both ways.
class SurfaceReductionTree : public ::testing::TestWithParam<GlobalAlgorithm> {};

TEST_P(SurfaceReductionTree, FloorBesideDispersiveGlassGetsItsExactColour) {
  Scene s = greyFloorScene();
  s.render.algorithm = GetParam();
  s.render.maxDepth = 4;
  s.render.dispersion = DispersionMode::Split;
  Material glass = build::glass(1.5f, 0.9f, 0.1f);
  glass.ior = namedIor("N-SF11");
  glass.m = 60;
  s.materials[0] = glass;
  std::string why;
  const auto red = surfaceReduction(s, &why);
  ASSERT_TRUE(red) << why;
  EXPECT_EQ(red->flatShape, (std::vector<char>{0, 1}));
  EXPECT_FALSE(spectralReduction(s));
  auto centres = [&](const SkipOptions& skip, int spp, WavelengthSampling sampling) {
    return renderCentres(s, skip, spp, sampling);
  };
  SkipOptions on = SkipOptions{}, off = SkipOptions{};  // every skip on, and the same without this one
  off.reduceWavelengths = false;
  const Film a = centres(on, 2, WavelengthSampling::Visible), b = centres(off, 2, WavelengthSampling::Visible),
             ref = centres(off, 256, WavelengthSampling::Even);
  const PinholeCamera cam(s.camera);
  const EmbreeScene geo(s);
  int floorPixels = 0, glassPixels = 0;
  double worstOn = 0.0, worstOff = 0.0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      Hit h;
      if (!geo.intersect(cam.generateRay(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f), h)) continue;
      const Imath::V3d p = a.pixelXyz(x, y), q = b.pixelXyz(x, y), r = ref.pixelXyz(x, y);
      if (h.shape == 1) {
        ++floorPixels;
        for (int c = 0; c < 3; ++c) {
          worstOn = std::max(worstOn, std::fabs(p[c] - r[c]) / r.y);
          worstOff = std::max(worstOff, std::fabs(q[c] - r[c]) / r.y);
        }
      } else {
        ++glassPixels;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], q[c], 1e-5 * std::max(q.y, 1e-6)) << x << "," << y;
      }
    }
  EXPECT_GT(floorPixels, 100);
  EXPECT_GT(glassPixels, 50);
  EXPECT_LT(worstOn, 1e-3);
  EXPECT_GT(worstOff, 1e-2);
}

INSTANTIATE_TEST_SUITE_P(WhittedAndHall, SurfaceReductionTree,
                         ::testing::Values(GlobalAlgorithm::Whitted, GlobalAlgorithm::Hall),
                         [](const auto& info) { return std::string(globalAlgorithmName(info.param)); });
