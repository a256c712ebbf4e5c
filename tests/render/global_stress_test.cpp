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
  s.camera.position = {0, 0.05f, -6};  // nearly grazing the floor at y = 0
  s.camera.lookAt = {0, 0.3f, 0};
  s.camera.fovDeg = 60;
  Material dense = gt::glass(4.0f, 0.9f, 1.0f);
  dense.optics.absorption = Spectrum::constant(0.5f);
  const int d = gt::addMaterial(s, dense);
  Material disp = gt::glass(1.5f, 0.95f, 1.0f);
  disp.ior = namedIor("N-SF11");
  disp.optics.filterT = Spectrum::constant(0.7f);
  const int g = gt::addMaterial(s, disp);
  Material metal;
  metal.name = "gold";
  metal.kd = Spectrum::constant(0.1f);
  metal.ks = Spectrum::constant(1.0f);
  metal.m = 500;
  metal.ior = namedIor("gold");
  metal.hasIor = true;
  const int mt = gt::addMaterial(s, metal);
  Material floor;
  floor.name = "floor";
  floor.kd = Spectrum::constant(0.7f);
  floor.ks = Spectrum::constant(0.3f);
  floor.ka = Spectrum::constant(0.3f);
  floor.ior = Ior::constant(1.33f);
  floor.hasIor = true;
  const int fl = gt::addMaterial(s, floor);
  gt::addSphere(s, {-1.2f, 0.8f, 0}, 0.8f, d);
  gt::addSphere(s, {0.5f, 0.7f, 0.5f}, 0.7f, g);
  gt::addSphere(s, {1.8f, 0.5f, -0.5f}, 0.5f, mt);
  gt::addBox(s, {-0.4f, 0.0f, -2.0f}, {0.2f, 1.5f, -1.6f}, d);
  Shape pl;
  pl.type = ShapeType::Plane;
  pl.normal = {0, 1, 0};
  pl.material = fl;
  s.shapes.push_back(pl);
  Light amb;
  amb.type = LightType::Ambient;
  amb.intensity = Spectrum::constant(0.1f);
  Light pt;
  pt.type = LightType::Point;
  pt.position = {0, 5, -2};
  pt.intensity = Spectrum::blackbody(4000).scaled(0.01f);
  Light back = pt;
  back.position = {-1, 2, 4};
  s.lights = {amb, pt, back};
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
