// Total internal reflection in a right-angle glass prism (a Porro prism): a ray enters the lower
// leg face at normal incidence, meets the hypotenuse at 45° from inside and leaves through the
// other leg towards an emitter of radiance E(λ). For n = 1.5 the critical angle asin(1/n) =
// 41.8° is below 45°: the hypotenuse reflects totally, no ray is refracted there, and
//   Hall (k_s = 1, transmitted terms weighted by k_t = 1): L = T_f(0)·R_f(45°)·T_f(0)·E = (1 − r0)²·E,
//     r0 = ((n − 1)/(n + 1))², R_f = 1 at total reflection;
//   Whitted (k_s = 0, k_t = 1): the k_t share of the totally reflected ray goes along R: L = E.
// For n = 1.3 (critical angle 50.3° > 45°) the hypotenuse refracts and only the Fresnel part
// R_f(45°) reaches the emitter. max_depth 3 keeps the closed forms exact: the next path to the
// emitter needs two more internal reflections (depth 7).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "global_test_util.h"

using namespace spectral;

namespace {

Scene porro(float n, GlobalAlgorithm algo) {
  Scene s = gt::baseScene();
  s.render.algorithm = algo;
  s.render.maxDepth = 3;
  Material g = build::glass(n, 1.0f, algo == GlobalAlgorithm::Hall ? 1.0f : 0.0f);
  g.optics.hallTransmission = HallTransmissionCoefficient::Kt;
  const int gm = build::addMaterial(s, g);
  const int em = build::addMaterial(s, build::emitter(Spectrum::constant(3.0f)));
  // Cross-section: right angle at the origin, legs along +x and +y, hypotenuse (2, 0)–(0, 2).
  s.shapes.push_back(build::prism({{0.0f, 0.0f}, {2.0f, 0.0f}, {0.0f, 2.0f}}, -3.0f, 3.0f, gm));
  // The emitter left of the prism, facing +x, 0 ≤ y ≤ 3: it catches the totally reflected ray
  // (at y = 1.5) but not the one the hypotenuse refracts for n = 1.3 (up and left at 66.8° from
  // its normal: at x = −4 it is at y = 12.7).
  s.shapes.push_back(build::quad({-4, 0, -50}, {0, 3, 0}, {0, 0, 100}, em));
  return s;
}

const Ray kIn = gt::ray({0.5f, -2.0f, 0.0f}, {0, 1, 0});

}  // namespace

TEST(TotalReflection, ChainReflectsAtTheHypotenuseOnlyBeyondTheCriticalAngle) {
  for (float n : {1.5f, 1.3f}) {
    const Scene s = porro(n, GlobalAlgorithm::Hall);
    const EmbreeScene geo(s);
    const HallIntegrator<4> integ(s, geo);
    const auto chain = integ.transmittedChain(kIn, SampledWavelengths<4>::even(0.5f), 0, 3);
    ASSERT_GE(chain.size(), 2u);
    EXPECT_NEAR(chain[1].P.x, 0.5f, 1e-4f);  // on the hypotenuse x + y = 2
    EXPECT_NEAR(chain[1].P.y, 1.5f, 1e-4f);
    EXPECT_EQ(chain[1].tir, n > std::sqrt(2.0f)) << n;  // 45° > asin(1/n) ⇔ n > √2
    if (chain[1].tir) {
      EXPECT_NEAR(chain[1].dirOut.x, -1.0f, 1e-5f);  // along −x, towards the left leg
      EXPECT_NEAR(chain[1].dirOut.y, 0.0f, 1e-5f);
    }
  }
}

TEST(TotalReflection, HallReflectsEverythingAtTheHypotenuse) {
  const auto w = SampledWavelengths<4>::even(0.5f);
  {
    RayCounters rc;
    const auto L = gt::traceOnce<HallIntegrator>(porro(1.5f, GlobalAlgorithm::Hall), kIn, w, &rc);
    const double r0 = std::pow(0.5 / 2.5, 2.0);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(L[i], (1 - r0) * (1 - r0) * 3.0, 1e-4);  // float rounding
    // Refracted rays: the entry and the exit through the left leg; none at the hypotenuse (its
    // second visit, at depth 3, reflects totally too).
    EXPECT_EQ(rc.refracted, 2u);
  }
  {
    RayCounters rc;
    const auto L = gt::traceOnce<HallIntegrator>(porro(1.3f, GlobalAlgorithm::Hall), kIn, w, &rc);
    const double r0 = std::pow(0.3 / 2.3, 2.0);
    const double rf = gt::fresnel(std::cos(std::numbers::pi / 4), 1.3, 1.0);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(L[i], (1 - r0) * rf * (1 - r0) * 3.0, 1e-4);
    EXPECT_GE(rc.refracted, 3u);  // the hypotenuse refracts too
  }
}

TEST(TotalReflection, WhittedSendsTheTransmittedShareAlongR) {
  const auto L = gt::traceOnce<WhittedIntegrator>(porro(1.5f, GlobalAlgorithm::Whitted), kIn, SampledWavelengths<4>::even(0.5f));
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(L[i], 3.0f, 1e-5f);
}
