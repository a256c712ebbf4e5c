// No NaN or Inf in any image, every pixel non-negative, under stress: indices up to 4 (and a
// dispersive glass), grazing views of spheres and a floor, deep recursion (max_depth 12,
// threshold 0), every global algorithm and filter with negative lobes excluded from the sign
// check (Mitchell may ring below 0 by design; its images must still be finite).
#include <gtest/gtest.h>

#include <cmath>

#include "global_test_util.h"
#include "spectral/color/ior_catalog.h"
#include "spectral/render/renderer.h"

using namespace spectral;

namespace {

Scene stress(GlobalAlgorithm algo) {
  Scene s = gt::baseScene(40, 30);
  s.render.algorithm = algo;
  s.render.maxDepth = 12;
  s.camera = build::camera({0, 0.05f, -6}, {0, 0.3f, 0}, 40, 30, 60);  // nearly grazing the floor at y = 0
  Material dense = build::glass(4.0f, 0.9f, 1.0f);
  dense.optics.absorption = Spectrum::constant(0.5f);
  const int d = build::addMaterial(s, dense);
  Material disp = build::glass(1.5f, 0.95f, 1.0f);
  disp.ior = namedIor("N-SF11");
  disp.optics.filterT = Spectrum::constant(0.7f);
  const int g = build::addMaterial(s, disp);
  Material metal = build::material("gold", PhongModel{}, Spectrum::constant(0.1f), Spectrum::constant(1.0f), 500);
  metal.ior = namedIor("gold");
  metal.hasIor = true;
  const int mt = build::addMaterial(s, metal);
  Material floor = build::material("floor", PhongModel{}, Spectrum::constant(0.7f), Spectrum::constant(0.3f));
  floor.ka = Spectrum::constant(0.3f);
  floor.ior = Ior::constant(1.33f);
  floor.hasIor = true;
  const int fl = build::addMaterial(s, floor);
  s.shapes.push_back(build::sphere({-1.2f, 0.8f, 0}, 0.8f, d));
  s.shapes.push_back(build::sphere({0.5f, 0.7f, 0.5f}, 0.7f, g));
  s.shapes.push_back(build::sphere({1.8f, 0.5f, -0.5f}, 0.5f, mt));
  s.shapes.push_back(build::box({-0.4f, 0.0f, -2.0f}, {0.2f, 1.5f, -1.6f}, d));
  s.shapes.push_back(build::plane({0, 0, 0}, {0, 1, 0}, fl));
  const Spectrum I = Spectrum::blackbody(4000).scaled(0.01f);
  s.lights = {build::ambientLight(Spectrum::constant(0.1f)), build::pointLight({0, 5, -2}, I),
              build::pointLight({-1, 2, 4}, I)};
  return s;
}

}  // namespace

TEST(GlobalStress, NoNaNOrInfAndNoNegativePixels) {
  for (auto algo : {GlobalAlgorithm::Local, GlobalAlgorithm::Whitted, GlobalAlgorithm::Hall}) {
    for (const PixelFilterSpec& f : {PixelFilterSpec::box(), PixelFilterSpec::gaussian(), PixelFilterSpec::mitchell()}) {
      Scene s = stress(algo);
      if (f.type == PixelFilterType::Gaussian) s.render.dispersion = DispersionMode::Hero;  // both modes
      RenderOptions o;
      o.wavelengths = 8;
      o.spp = 4;
      o.filter = f;
      o.progress = false;
      Renderer r(s, o);
      const Film film = r.render();
      for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) {
          const Imath::V3d v = film.pixelXyz(x, y);
          for (int a = 0; a < 3; ++a) {
            ASSERT_TRUE(std::isfinite(v[a])) << globalAlgorithmName(algo) << " " << x << "," << y;
            if (f.type != PixelFilterType::Mitchell) {
              ASSERT_GE(v[a], 0.0) << globalAlgorithmName(algo) << " " << x << "," << y;
            }
          }
        }
      if (algo != GlobalAlgorithm::Local) {
        EXPECT_GT(r.stats().rays.refracted, 0u);
        EXPECT_GT(r.stats().rays.heroSplits, 0u);  // N-SF11 disperses
      }
    }
  }
}
