// Beer–Lambert through a slab of known thickness, per wavelength: a closed box of thickness
// d = 2 (absorption a(λ), k_t = 1, no reflection) in front of an emitter of radiance E(λ). A ray
// through it carries E(λ)·e^(−a(λ)·l), l the length inside:
//   normal incidence, n = 1 or 1.5:  l = d
//   30° incidence, n = 1:            l = d/cos 30°
//   30° incidence, n = 1.5 (Whitted: no Fresnel factor): l = d/cos ψ, sin ψ = sin 30°/1.5
// and under Hall (k_t weighting the transmitted terms, k_s = 0) the two interfaces add
// T_f² = (1 − ((n − 1)/(n + 1))²)² at normal incidence.
//
// Tolerance: rays leave each surface offset by 10⁻⁴ (EmbreeScene::rayOffset at |P| ≤ 1), so the
// path inside is shorter than l by at most 2·10⁻⁴/cos; with a ≤ 1.2 the exponent a·l is off by
// at most 3·10⁻⁴, plus float rounding (~10⁻⁶): |ln(L/E) + a·l| ≤ 4·10⁻⁴.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "global_test_util.h"

using namespace spectral;

namespace {

constexpr float kD = 2.0f;

// a(λ) rising from 0.2 at 360 nm to 1.2 at 830 nm, with a bump: different at every wavelength.
Spectrum absorptionSpectrum() { return Spectrum::table({360, 500, 600, 830}, {0.2f, 0.9f, 0.4f, 1.2f}); }
Spectrum emission() { return Spectrum::table({360, 830}, {2.0f, 0.5f}); }

Scene slabScene(float n, GlobalAlgorithm algo) {
  Scene s = gt::baseScene();
  s.render.algorithm = algo;
  s.render.maxDepth = 8;
  Material g = build::glass(n);
  g.optics.absorption = absorptionSpectrum();
  g.optics.hallTransmission = HallTransmissionCoefficient::Kt;
  const int gm = build::addMaterial(s, g);
  const int em = build::addMaterial(s, build::emitter(emission()));
  s.shapes.push_back(build::box({-20, -20, 0}, {20, 20, kD}, gm));
  s.shapes.push_back(build::quad({-100, -100, 6}, {0, 200, 0}, {200, 0, 0}, em));  // faces −z, towards the slab
  return s;
}

template <class Integ>
void expectBeer(const Scene& s, Imath::V3f dir, double pathLength, double interfaceFactor) {
  const EmbreeScene geo(s);
  const Integ integ(s, geo);
  const auto w = SampledWavelengths<16>::even(0.5f);
  RayCounters rc;
  const auto L = gt::li<16>(integ, gt::ray({0, 0, -1}, dir), w, &rc);
  EXPECT_GE(rc.refracted, 2u);
  for (int i = 0; i < 16; ++i) {
    const double a = absorptionSpectrum()(w.lambda[i]), E = emission()(w.lambda[i]);
    ASSERT_GT(L[i], 0.0f) << w.lambda[i];
    EXPECT_NEAR(std::log(L[i] / (E * interfaceFactor)), -a * pathLength, 4e-4) << "λ " << w.lambda[i] << " nm";
  }
}

}  // namespace

TEST(BeerSlab, NormalIncidencePerWavelength) {
  expectBeer<WhittedIntegrator<16>>(slabScene(1.0f, GlobalAlgorithm::Whitted), {0, 0, 1}, kD, 1.0);
  expectBeer<WhittedIntegrator<16>>(slabScene(1.5f, GlobalAlgorithm::Whitted), {0, 0, 1}, kD, 1.0);
}

TEST(BeerSlab, ObliqueIncidenceLengthensThePath) {
  const double t = 30.0 * std::numbers::pi / 180.0;
  const Imath::V3f dir(static_cast<float>(std::sin(t)), 0.0f, static_cast<float>(std::cos(t)));
  expectBeer<WhittedIntegrator<16>>(slabScene(1.0f, GlobalAlgorithm::Whitted), dir, kD / std::cos(t), 1.0);
  const double psi = std::asin(std::sin(t) / 1.5);
  expectBeer<WhittedIntegrator<16>>(slabScene(1.5f, GlobalAlgorithm::Whitted), dir, kD / std::cos(psi), 1.0);
}

TEST(BeerSlab, HallAddsTheFresnelTransmittanceOfBothInterfaces) {
  const double r0 = std::pow((1.5 - 1.0) / (1.5 + 1.0), 2.0);
  expectBeer<HallIntegrator<16>>(slabScene(1.5f, GlobalAlgorithm::Hall), {0, 0, 1}, kD, (1 - r0) * (1 - r0));
}

TEST(BeerSlab, NoAbsorptionOutsideTheMedium) {
  // The same slab without absorption passes E unchanged (Whitted, n = 1): the attenuation above
  // is the medium's, not the interfaces'.
  Scene s = slabScene(1.0f, GlobalAlgorithm::Whitted);
  s.materials[0].optics.absorption = Spectrum::constant(0.0f);
  const EmbreeScene geo(s);
  const WhittedIntegrator<8> integ(s, geo);
  const auto w = SampledWavelengths<8>::even(0.5f);
  const auto L = gt::li<8>(integ, gt::ray({0, 0, -1}, {0, 0, 1}), w);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(L[i], emission()(w.lambda[i]), 1e-5f);
}
