// The OpenGL fixed-function model (spectral/models/README.md, "OpenGL fixed function") against
// the equation evaluated by hand: emission, global ambient, and two lights (a spot light with attenuation and a
// directional light) with their own ambient, diffuse and specular colours.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "spectral/models/light_sources.h"
#include "spectral/models/local_model.h"
#include "spectral/models/opengl.h"
#include "tests/support/scene_builder.h"

using namespace spectral;

namespace {
SampledSpectrum<4> ss(float a, float b, float c, float d) { return SampledSpectrum<4>(std::array<float, 4>{a, b, c, d}); }
}  // namespace

TEST(OpenGLModel, MatchesTheHandEvaluatedEquation) {
  SurfaceCoefficients<4> c;
  c.emission = ss(0.01f, 0.02f, 0.0f, 0.05f);
  c.ka = ss(0.2f, 0.3f, 0.4f, 0.5f);
  c.kd = ss(0.6f, 0.5f, 0.4f, 0.3f);
  c.ks = ss(0.9f, 0.8f, 0.7f, 0.6f);
  c.m = 20;
  const auto Camb = ss(0.1f, 0.1f, 0.2f, 0.2f);

  // Surface point P = origin, N = +z, viewer at (0, −1, 2).
  const Imath::V3f P(0, 0, 0), N(0, 0, 1);
  const Imath::V3f eye(0, -1, 2);
  const Imath::V3f A = (eye - P).normalized();
  const ShadingContext ctx = ShadingContext::make(N, A);

  // Light 1: spot at (1, 0.5, 3) aimed at (0.2, 0, 0), exponent k = 3, cut-off α = 30°,
  // k_const = 1, k_lin = 0.1, k_quad = 0.02.
  const Imath::V3f spotPos(1, 0.5f, 3);
  // I = 1 is unused by the OpenGL model: it has its own colours. Attenuation [k_quad, k_lin,
  // k_const] = [c0, c1, c2].
  Light spot = build::spotLight(spotPos, (Imath::V3f(0.2f, 0, 0) - spotPos).normalized(), 30, 3, Spectrum::constant(1.0f),
                                {0.02f, 0.1f, 1.0f});
  spot.opengl = {Spectrum::constant(0.3f), Spectrum::constant(2.0f), Spectrum::constant(1.5f)};
  // Light 2: directional from (−1, 0, 1) (travelling along (1, 0, −1)).
  Light dl = build::directionalLight(Imath::V3f(1, 0, -1).normalized(), Spectrum::constant(0.7f));
  dl.opengl.ambient = Spectrum::constant(0.05f);  // C_Ldiff = C_Lspek = I by default

  SampledWavelengths<4> w;
  w.lambda = {450, 520, 600, 680};
  w.pdf = {1, 1, 1, 1};
  std::vector<OpenGLLight<4>> lights;
  for (const Light* l : {&spot, &dl}) {
    LightSample s;
    ASSERT_TRUE(sampleLight(*l, P, 0, 0.5f, 0.5f, s));
    lights.push_back({s.L, s.factor, lightSpectra(*l, w, true)});
  }
  const auto C = openglModel(c, ctx, Camb, lights);

  // By hand, in double.
  const double pi = std::numbers::pi;
  auto unit = [](double x, double y, double z) {
    const double l = std::sqrt(x * x + y * y + z * z);
    return std::array<double, 3>{x / l, y / l, z / l};
  };
  const auto a = unit(0, -1, 2);
  // Spot: L1 = (1, 0.5, 3)/|·|, r = √10.25, δ between L_s and −L1.
  const double r1 = std::sqrt(1 + 0.25 + 9);
  const auto L1 = unit(1, 0.5, 3);
  const auto Ls = unit(0.2 - 1, 0 - 0.5, 0 - 3);
  const double cosDelta = -(L1[0] * Ls[0] + L1[1] * Ls[1] + L1[2] * Ls[2]);
  ASSERT_GT(cosDelta, std::cos(30 * pi / 180));  // inside the cone
  const double f1 = 1.0 / (0.02 * r1 * r1 + 0.1 * r1 + 1.0);
  const double s1 = std::pow(cosDelta, 3);
  const double NL1 = L1[2];
  const auto H1 = unit(L1[0] + a[0], L1[1] + a[1], L1[2] + a[2]);
  const double NH1 = H1[2];
  // Directional: L2 = (−1, 0, 1)/√2, f = s = 1.
  const auto L2 = unit(-1, 0, 1);
  const auto H2 = unit(L2[0] + a[0], L2[1] + a[1], L2[2] + a[2]);
  const double NL2 = L2[2], NH2 = H2[2];
  for (int i = 0; i < 4; ++i) {
    const double ka = c.ka[i], kd = c.kd[i], ks = c.ks[i];
    const double light1 = f1 * s1 * (ka * 0.3 + kd * 2.0 * NL1 + ks * 1.5 * std::pow(NH1, 20));
    const double light2 = 1.0 * 1.0 * (ka * 0.05 + kd * 0.7 * NL2 + ks * 0.7 * std::pow(NH2, 20));
    const double expected = c.emission[i] + ka * Camb[i] + light1 + light2;
    EXPECT_NEAR(C[i], expected, 1e-5 * expected) << "λ " << w.lambda[i];  // float vs double
  }
}

TEST(OpenGLModel, SpecularNeedsTheLightInFrontAndAmbientDoesNot) {
  SurfaceCoefficients<4> c;
  c.ka = SampledSpectrum<4>(0.5f);
  c.kd = SampledSpectrum<4>(0.5f);
  c.ks = SampledSpectrum<4>(1.0f);
  c.m = 5;
  LightSpectra<4> l;
  l.glAmbient = SampledSpectrum<4>(0.2f);
  l.glDiffuse = l.glSpecular = SampledSpectrum<4>(1.0f);
  // Light below the surface but H still above it: C_Ls = 0 because N·L ≤ 0.
  const auto ctx = ShadingContext::make({0, 0, 1}, Imath::V3f(0, 0.2f, 1).normalized()).withLight(Imath::V3f(0, -1, -0.05f).normalized());
  ASSERT_GT(ctx.NdotH(), 0.0f);
  EXPECT_TRUE(localLightTerm(OpenGLModel{}, c, ctx, l).isZero());
  EXPECT_FLOAT_EQ(localLightAmbient(OpenGLModel{}, c, l)[0], 0.1f);  // k_a·C_Lamb regardless
  EXPECT_TRUE(localLightAmbient(PhongModel{}, c, l).isZero());
}
