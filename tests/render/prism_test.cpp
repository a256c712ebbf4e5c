// A 60° N-BK7 prism: the minimum deviation per wavelength, measured from rays traced through the
// renderer's refraction code (RecursiveTracer::transmittedChain: the same media, interface and
// Snell code as the Whitted and Hall integrators), against the closed form
//   δ_min = 2·asin(n(λ)·sin(A/2)) − A.
// n(λ) on the reference side is Schott's published Sellmeier formula for N-BK7, written out here
// (B1 = 1.03961212, B2 = 0.231792344, B3 = 1.01046945, C1 = 0.00600069867 µm²,
// C2 = 0.0200179144 µm², C3 = 103.560653 µm²; Schott optical glass data sheet, N-BK7), not the
// library's catalogue. The minimum over the incidence angle is found by golden-section search on
// the traced deviation.
//
// Tolerance 0.05° (the issue's). The search brackets the minimum to 10⁻⁶ rad; float directions
// give the deviation to ~10⁻⁶ rad; the catalogue's n and the formula here agree to 10⁻⁶.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "global_test_util.h"

using namespace spectral;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kApex = 60.0 * kPi / 180.0;

double nBK7(double lambdaNm) {
  const double l2 = lambdaNm * lambdaNm * 1e-6;
  const double n2 = 1.0 + 1.03961212 * l2 / (l2 - 0.00600069867) + 0.231792344 * l2 / (l2 - 0.0200179144) +
                    1.01046945 * l2 / (l2 - 103.560653);
  return std::sqrt(n2);
}

// Equilateral cross-section: base (−1, 0)–(1, 0), apex (0, √3); extruded along z.
Scene prismScene() {
  Scene s = gt::baseScene();
  s.render.algorithm = GlobalAlgorithm::Whitted;
  Material g = build::glass(1.5f);
  g.ior = Ior::sellmeier({1.03961212, 0.231792344, 1.01046945}, {0.00600069867, 0.0200179144, 103.560653}, "N-BK7");
  const int gm = build::addMaterial(s, g);
  s.shapes.push_back(build::prism({{-1.0f, 0.0f}, {1.0f, 0.0f}, {0.0f, std::sqrt(3.0f)}}, -5.0f, 5.0f, gm));
  return s;
}

// The deviation (radians) of a ray that meets the left face at incidence theta (radians), from
// the trace; NaN if it does not pass through two faces.
template <int N>
double deviation(const RecursiveTracer<N>& t, const SampledWavelengths<N>& w, int lane, double theta) {
  // Left face from (−1, 0) to (0, √3): outward normal (−cos 30°, sin 30°). The incident
  // direction is −normal turned by theta towards the apex side, so that the refracted ray runs
  // towards the right face.
  const double phi = -kPi / 6.0 + theta;
  const Imath::V3f d(static_cast<float>(std::cos(phi)), static_cast<float>(std::sin(phi)), 0.0f);
  const Imath::V3f mid(-0.5f, std::sqrt(3.0f) / 2.0f, 0.0f);
  const auto chain = t.transmittedChain(gt::ray(mid - 5.0f * d, d), w, lane, 4);
  if (chain.size() < 2 || chain[0].tir || chain[1].tir || !chain[0].entering || chain[1].entering) return std::nan("");
  const Imath::V3f out = chain[1].dirOut;
  return std::acos(std::clamp(static_cast<double>(d.dot(out)) / out.length(), -1.0, 1.0));
}

}  // namespace

TEST(Prism, MinimumDeviationPerWavelengthMatchesTheClosedForm) {
  const Scene s = prismScene();
  const EmbreeScene geo(s);
  const WhittedIntegrator<16> integ(s, geo);
  const auto w = SampledWavelengths<16>::even(0.5f);  // 16 wavelengths from 374.7 to 815.3 nm
  double prev = -1.0;
  for (int lane = 0; lane < 16; ++lane) {
    const double n = nBK7(w.lambda[lane]);
    // Golden-section search for the minimum of δ(θ) over θ in [35°, 75°].
    double a = 35.0 * kPi / 180.0, b = 75.0 * kPi / 180.0;
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    double c = b - g * (b - a), d = a + g * (b - a);
    double fc = deviation(integ, w, lane, c), fd = deviation(integ, w, lane, d);
    while (b - a > 1e-6) {
      ASSERT_TRUE(std::isfinite(fc) && std::isfinite(fd)) << "lane " << lane;
      if (fc < fd) {
        b = d, d = c, fd = fc;
        c = b - g * (b - a);
        fc = deviation(integ, w, lane, c);
      } else {
        a = c, c = d, fc = fd;
        d = a + g * (b - a);
        fd = deviation(integ, w, lane, d);
      }
    }
    const double measured = std::min(fc, fd) * 180.0 / kPi;
    const double expected = (2.0 * std::asin(n * std::sin(kApex / 2.0)) - kApex) * 180.0 / kPi;
    EXPECT_NEAR(measured, expected, 0.05) << "λ " << w.lambda[lane] << " nm, n " << n;
    // Normal dispersion: blue deviates more than red.
    if (prev >= 0.0) {
      EXPECT_LT(measured, prev) << "λ " << w.lambda[lane];
    }
    prev = measured;
    // At the minimum the ray crosses the prism parallel to its base (θ = asin(n·sin(A/2))). δ is
    // quadratic there, so float noise of ~10⁻⁷ rad in δ leaves θ uncertain by ~√10⁻⁷ ≈ 3·10⁻⁴ rad.
    EXPECT_NEAR((a + b) / 2.0, std::asin(n * std::sin(kApex / 2.0)), 2e-3) << "λ " << w.lambda[lane];
  }
}
