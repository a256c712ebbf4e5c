// Every local model at extreme parameters: no NaN, no Inf, nothing negative. Exponents up to
// m = 1e4 (and down to 1e-3), grazing light and view (cosines down to 1e-7 and exactly 0),
// light and viewer opposite (L = −A, where H is undefined), indices of refraction up to 4 (and
// a strongly absorbing metal), microfacet roughness from 1e-4 to 1, and huge intensities.
#include <gtest/gtest.h>

#include <cmath>

#include "spectral/models/fog.h"
#include "spectral/models/light_sources.h"
#include "spectral/models/local_model.h"
#include "tests/support/scene_builder.h"

using namespace spectral;

namespace {

void expectSane(const SampledSpectrum<4>& L, const std::string& what) {
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(std::isfinite(L[i])) << what << " λ" << i << " = " << L[i];
    EXPECT_GE(L[i], 0.0f) << what << " λ" << i;
  }
}

Imath::V3f fromAngles(float cosTheta, float phi) {
  const float s = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
  return Imath::V3f(s * std::cos(phi), s * std::sin(phi), cosTheta).normalized();
}

}  // namespace

TEST(Stress, EveryModelStaysFiniteAndNonNegative) {
  const LocalModel models[] = {LambertModel{}, PhongModel{}, BlinnPhongModel{}, BlinnModel{}, OpenGLModel{}};
  const MicrofacetDistribution dists[] = {MicrofacetDistribution::Gaussian, MicrofacetDistribution::Beckmann,
                                          MicrofacetDistribution::TrowbridgeReitz};
  const float cosines[] = {1.0f, 0.5f, 1e-3f, 1e-7f, 0.0f, -1e-7f, -0.5f};
  const float exponents[] = {1e-3f, 1.0f, 100.0f, 1e4f};
  const float roughness[] = {1e-4f, 0.05f, 0.5f, 1.0f};
  struct Iface {
    float n, k;
  };
  const Iface ifaces[] = {{1.0003f, 0}, {1.33f, 0}, {2.417f, 0}, {4.0f, 0}, {0.2f, 3.5f}, {4.0f, 10.0f}};
  const SampledSpectrum<4> I(std::array<float, 4>{1e-3f, 1.0f, 1e6f, 1e20f});
  LightSpectra<4> ls;
  ls.I = ls.glDiffuse = ls.glSpecular = ls.glAmbient = I;
  int n = 0;
  for (auto model : models)
    for (float ca : cosines)
      for (float cl : cosines)
        for (float phi : {0.0f, 1.0f, 3.14159265f})
          for (float m : exponents) {
            SurfaceCoefficients<4> c;
            c.ka = c.kd = c.ks = SampledSpectrum<4>(1.0f);
            c.m = m;
            const auto A = fromAngles(ca, 0.0f), L = fromAngles(cl, phi);
            const auto ctx = ShadingContext::make({0, 0, 1}, A).withLight(L);
            if (!std::holds_alternative<BlinnModel>(model)) {
              expectSane(localLightTerm(model, c, ctx, ls), std::string(localModelName(model)));
              expectSane(localLightAmbient(model, c, ls), "ambient");
              ++n;
              continue;
            }
            for (auto d : dists)
              for (float r : roughness)
                for (const auto& f : ifaces) {
                  c.n = SampledSpectrum<4>(f.n);
                  c.k = SampledSpectrum<4>(f.k);
                  c.conductor = f.k > 0;
                  expectSane(localLightTerm(BlinnModel{d, r}, c, ctx, ls), "blinn");
                  ++n;
                }
          }
  EXPECT_GT(n, 1000);
  // L = −A exactly: H is undefined and taken as 0; nothing may blow up.
  SurfaceCoefficients<4> c;
  c.kd = c.ks = SampledSpectrum<4>(1.0f);
  c.n = SampledSpectrum<4>(1.5f);
  const auto ctx = ShadingContext::make({0, 0, 1}, Imath::V3f(0.6f, 0, 0.8f)).withLight(Imath::V3f(-0.6f, 0, -0.8f));
  for (auto model : models) expectSane(localLightTerm(model, c, ctx, ls), "L = −A");
}

TEST(Stress, LightsAtExtremeGeometry) {
  const Light spot = build::spotLight({0, 0, 0}, {0, -1, 0}, 180, 1e4f, Spectrum::constant(1.0f), {1e-30f, 0, 0});
  LightSample s;
  for (const Imath::V3f& P : {Imath::V3f(0, -1e-30f, 0), Imath::V3f(1e30f, -1, 0), Imath::V3f(0, 1, 0), Imath::V3f(1, -1e-20f, 0)}) {
    if (!sampleLight(spot, P, 0, 0.5f, 0.5f, s)) continue;
    EXPECT_TRUE(std::isfinite(s.factor));
    EXPECT_GE(s.factor, 0.0f);
  }
  const Light area = build::discAreaLight({0, 0, 0}, {0, -1, 0}, 1e-20f, Spectrum::constant(1.0f), 16);
  for (int k = 0; k < lightSampleCount(area); ++k)
    if (sampleLight(area, {0, -1e-3f, 0}, k, 0.99f, 0.01f, s)) {
      EXPECT_TRUE(std::isfinite(s.factor));
      EXPECT_GE(s.factor, 0.0f);
    }
  Fog f;
  f.nearDistance = 0;
  f.farDistance = 0;
  EXPECT_TRUE(std::isfinite(fogWeight(f, 0.0f)));
  EXPECT_TRUE(std::isfinite(fogWeight(f, std::nanf(""))));
}
