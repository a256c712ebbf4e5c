// No NaN or Inf in an image rendered with every local model at extreme parameters (m = 1e4,
// roughness 1e-4 and 1, n = 4, a strong metal), grazing views, every light type (a spot with
// c_s = 1e4, an area light almost edge-on, a goniometric light), and all pixel values ≥ 0.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "spectral/render/renderer.h"
#include "tests/support/scene_builder.h"

using namespace spectral;

TEST(LocalExtremes, EveryPixelFiniteAndNonNegative) {
  Scene s;
  s.camera = build::camera({0, 0.05f, -6}, {0, 0.4f, 0}, 48, 32);  // grazing over the floor
  auto mat = [](LocalModel m, float e) {
    Material x = build::material("", m, Spectrum::table({400, 700}, {0.9f, 0.1f}), Spectrum::constant(1.0f), e);
    x.ka = x.kd;
    x.emission = Spectrum::constant(1e-3f);
    return x;
  };
  s.materials = {mat(PhongModel{}, 1e4f),
                 mat(BlinnPhongModel{}, 1e4f),
                 mat(OpenGLModel{}, 1e4f),
                 mat(BlinnModel{MicrofacetDistribution::Beckmann, 1e-4f}, 1),
                 mat(BlinnModel{MicrofacetDistribution::Gaussian, 1.0f}, 1),
                 mat(LambertModel{}, 1)};
  s.materials[3].ior = Ior::constant(4.0);
  s.materials[3].hasIor = true;
  s.materials[4].ior = Ior::conductor(4.0, 10.0);
  s.materials[4].hasIor = true;
  for (size_t i = 0; i < s.materials.size(); ++i)
    s.shapes.push_back(build::sphere({-2.5f + static_cast<float>(i), 0.4f, 0}, 0.4f, static_cast<int>(i)));
  s.shapes.push_back(build::plane({0, 0, 0}, {0, 1, 0}, 3));
  const auto table = std::make_shared<const GoniometricTable>(makeTypeCTable({0, 90, 180}, {0}, {1e5, 10, 0}, 1.0, "t"));
  s.lights = {build::ambientLight(Spectrum::constant(0.1f)),
              build::spotLight({0, 3, -1}, {0, -1, 0}, 90, 1e4f, Spectrum::blackbody(2000)),
              build::quadAreaLight({-3, 2, 3}, {6, 0, 0}, {0, -1e-3f, 1e-3f}, Spectrum::constant(1e6f), 4, true),  // almost edge-on
              build::goniometricLight({1, 2, -2}, {0, -1, 0}, {1, 0, 0}, table, Spectrum::constant(1.0f), {1, 0, 0}),
              build::directionalLight(Imath::V3f(0, -1e-4f, 1).normalized(), Spectrum::constant(1e3f))};  // grazing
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
