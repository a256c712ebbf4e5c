// No NaN or Inf in an image rendered with every local model at extreme parameters (m = 1e4,
// roughness 1e-4 and 1, n = 4, a strong metal), grazing views, every light type (a spot with
// c_s = 1e4, an area light almost edge-on, a goniometric light), and all pixel values ≥ 0.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "spectral/render/renderer.h"

using namespace spectral;

TEST(LocalExtremes, EveryPixelFiniteAndNonNegative) {
  Scene s;
  s.camera.position = {0, 0.05f, -6};  // grazing over the floor
  s.camera.lookAt = {0, 0.4f, 0};
  s.camera.width = 48;
  s.camera.height = 32;
  auto mat = [](LocalModel m, float e) {
    Material x;
    x.model = m;
    x.ka = x.kd = Spectrum::table({400, 700}, {0.9f, 0.1f});
    x.ks = Spectrum::constant(1.0f);
    x.m = e;
    x.emission = Spectrum::constant(1e-3f);
    return x;
  };
  s.materials = {mat(LocalModel::Phong, 1e4f), mat(LocalModel::BlinnPhong, 1e4f), mat(LocalModel::OpenGL, 1e4f),
                 mat(LocalModel::Blinn, 1), mat(LocalModel::Blinn, 1), mat(LocalModel::Lambert, 1)};
  s.materials[3].ior = Ior::constant(4.0);
  s.materials[3].roughness = 1e-4f;
  s.materials[3].hasIor = true;
  s.materials[4].ior = Ior::conductor(4.0, 10.0);
  s.materials[4].roughness = 1.0f;
  s.materials[4].distribution = MicrofacetDistribution::Gaussian;
  s.materials[4].hasIor = true;
  for (size_t i = 0; i < s.materials.size(); ++i) {
    Shape sp;
    sp.type = ShapeType::Sphere;
    sp.center = {-2.5f + static_cast<float>(i), 0.4f, 0};
    sp.radius = 0.4f;
    sp.material = static_cast<int>(i);
    s.shapes.push_back(sp);
  }
  Shape floor;
  floor.type = ShapeType::Plane;
  floor.normal = {0, 1, 0};
  floor.material = 3;
  s.shapes.push_back(floor);
  Light amb;
  amb.type = LightType::Ambient;
  amb.intensity = Spectrum::constant(0.1f);
  Light spot;
  spot.type = LightType::Spot;
  spot.position = {0, 3, -1};
  spot.direction = {0, -1, 0};
  spot.spotExponent = 1e4f;
  spot.spotAngleDeg = 90;
  spot.intensity = Spectrum::blackbody(2000);
  Light area;
  area.type = LightType::Area;
  area.corner = {-3, 2, 3};
  area.edge1 = {6, 0, 0};
  area.edge2 = {0, -1e-3f, 1e-3f};  // almost edge-on
  area.intensity = Spectrum::constant(1e6f);
  area.samples = 4;
  area.twoSided = true;
  Light gonio;
  gonio.type = LightType::Goniometric;
  gonio.position = {1, 2, -2};
  gonio.direction = {0, -1, 0};
  gonio.reference = {1, 0, 0};
  gonio.intensity = Spectrum::constant(1.0f);
  gonio.attenuation = {1, 0, 0};
  gonio.goniometric = std::make_shared<const GoniometricTable>(makeTypeCTable({0, 90, 180}, {0}, {1e5, 10, 0}, 1.0, "t"));
  Light dir;
  dir.type = LightType::Directional;
  dir.direction = Imath::V3f(0, -1e-4f, 1).normalized();  // grazing
  dir.intensity = Spectrum::constant(1e3f);
  s.lights = {amb, spot, area, gonio, dir};
  Fog f;
  f.color = Spectrum::constant(0.2f);
  f.nearDistance = 0;
  f.farDistance = 0;  // a step at 0
  f.kMin = 0.5f;
  s.fog = f;
  for (int n : {4, 16}) {
    RenderOptions o;
    o.progress = false;
    o.spp = 2;
    o.wavelengths = n;
    o.threads = 2;
    Renderer r(s, o);
    const Film film = r.render();
    for (int y = 0; y < film.height(); ++y)
      for (int x = 0; x < film.width(); ++x) {
        const auto p = film.pixelXyz(x, y);
        ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << x << "," << y;
        EXPECT_GE(p.y, 0.0) << x << "," << y;
      }
  }
}
