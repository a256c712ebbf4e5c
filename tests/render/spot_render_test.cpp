// A spot light on a plane, rendered: pixels outside the cone are black (and cost no shadow ray),
// pixels inside follow k_d·cos θ·f(r)·cos^c_s(δ)·I; and the OpenGL model through the integrator
// equals the models layer's openglModel for the same lights.
#include <gtest/gtest.h>

#include <cmath>

#include "local_test_util.h"
#include "spectral/models/light_sources.h"
#include "spectral/models/opengl.h"
#include "spectral/models/surface_coefficients.h"

using namespace spectral;
using namespace spectral::test;

namespace {
Light downSpot(float angleDeg = 25) {
  return build::spotLight({0.3f, 3.0f, -0.2f}, Imath::V3f(0.1f, -1.0f, 0.05f).normalized(), angleDeg, 4,
                          Spectrum::blackbody(4500).scaled(1e-6f), {0.05f, 0.0f, 1.0f});
}
}  // namespace

TEST(SpotRender, ZeroOutsideTheConeCosPowerInside) {
  Scene s = build::planeFromAbove(Spectrum::constant(0.8f), 32, 32, 4.0f, 70.0f);
  s.lights = {downSpot()};
  const Light& l = s.lights[0];
  const SpotLight& spot = *l.as<SpotLight>();
  const EmbreeScene geo(s);
  const LocalIntegrator<8> integ(s, geo);
  const auto w = SampledWavelengths<8>::sampleVisible(0.6f);
  int inside = 0, outside = 0;
  RayCounters rc;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      Hit hit;
      const auto L = pixelRadiance(s, geo, integ, x, y, w, &hit, &rc);
      const Imath::V3d P(hit.P.x, hit.P.y, hit.P.z), Lp(spot.position.x, spot.position.y, spot.position.z);
      const Imath::V3d d = P - Lp;
      const double r = d.length();
      const double cosDelta = d.normalized().dot(Imath::V3d(spot.direction.x, spot.direction.y, spot.direction.z));
      const double delta = std::acos(cosDelta) * 180.0 / 3.14159265358979323846;
      if (std::fabs(delta - 25.0) < 0.05) continue;  // the float boundary of the cone
      if (delta > 25.0) {
        ++outside;
        EXPECT_TRUE(L.isZero()) << "pixel " << x << "," << y << " δ = " << delta;
        continue;
      }
      ++inside;
      const double cosTheta = (Lp.y - P.y) / r;
      const double f = 1.0 / (0.05 * r * r + 1.0);
      for (int i = 0; i < 8; ++i) {
        const double expected = 0.8 * cosTheta * f * std::pow(cosDelta, 4) * l.intensity(w.lambda[i]);
        EXPECT_NEAR(L[i], expected, 2e-5 * expected) << "pixel " << x << "," << y;  // float geometry
      }
    }
  EXPECT_GT(inside, 20);
  EXPECT_GT(outside, 200);
  // Every point outside the cone skipped its shadow ray.
  EXPECT_GE(rc.shadowSkipped, static_cast<std::uint64_t>(outside));
  EXPECT_LE(rc.shadow, static_cast<std::uint64_t>(32 * 32 - outside));
}

TEST(SpotRender, OpenGLMaterialThroughTheIntegratorEqualsTheModel) {
  Scene s = build::planeFromAbove(Spectrum::constant(0.6f), 12, 12, 4.0f, 60.0f);
  Material& m = s.materials[0];
  m.model = OpenGLModel{};
  m.ka = Spectrum::constant(0.3f);
  m.ks = Spectrum::table({400, 700}, {0.2f, 0.9f});
  m.m = 12;
  m.emission = Spectrum::constant(0.01f);
  const Light amb = build::ambientLight(Spectrum::constant(0.2f));
  Light spot = downSpot(60);
  spot.opengl.ambient = Spectrum::constant(0.4f);
  spot.opengl.specular = Spectrum::blackbody(9000).scaled(1e-6f);
  s.lights = {amb, spot, build::directionalLight(Imath::V3f(-0.5f, -1, 0.3f).normalized(), Spectrum::constant(0.5f))};
  const EmbreeScene geo(s);
  const LocalIntegrator<4> integ(s, geo);
  const auto w = SampledWavelengths<4>::sampleUniform(0.4f);
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 12; ++x) {
      Hit hit;
      const auto L = pixelRadiance(s, geo, integ, x, y, w, &hit);
      const auto c = SurfaceCoefficients<4>::at(m, w);
      const auto ctx = ShadingContext::make({0, 1, 0}, (s.camera.position - hit.P).normalized());
      std::vector<OpenGLLight<4>> ls;
      for (const Light* l : {&s.lights[1], &s.lights[2]}) {
        LightSample smp;
        ASSERT_TRUE(sampleLight(*l, hit.P, 0, 0.5f, 0.5f, smp));
        ls.push_back({smp.L, smp.factor, lightSpectra(*l, w, true)});
      }
      const auto expected = openglModel(c, ctx, amb.intensity.sample(w), ls);
      for (int i = 0; i < 4; ++i) EXPECT_NEAR(L[i], expected[i], 1e-5f * expected[i]) << x << "," << y;
    }
}
