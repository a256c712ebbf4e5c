// White furnace tests: the camera at the centre of a closed sphere (radius R = 2) whose inside is
// a white material, lit so that the exact radiance of every surface point is known in the
// lecture's models (spectral/models/README.md). A renderer may lose light (a cut ray tree) but never gain it.
//
// Units: a constant radiance spectrum L gives Y = L on the film (film.h: ȳ normalised to ∫ȳ = 1).
#include "stress_util.h"

namespace {

using namespace stress;

constexpr double kR = 2.0;

std::string furnace(const std::string& material, const std::string& lights, const std::string& algorithm,
                    const std::string& render = "") {
  SceneParts p;
  p.material = material;
  p.lights = lights;
  p.algorithm = algorithm;
  p.render = render;
  p.objects = "[{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": " + std::to_string(kR) +
              ", \"material\": \"m\"}]";
  p.camera = "{\"position\": [0, 0, 0], \"look_at\": [0, 0, 1], \"fov\": 90, \"resolution\": [16, 12]}";
  return sceneJson(p);
}

struct YRange {
  double min = 1e300, max = -1e300, mean = 0;
};
YRange yRange(const spectral::Film& f) {
  YRange r;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      const double v = f.pixelXyz(x, y).y;
      r.min = std::min(r.min, v);
      r.max = std::max(r.max, v);
      r.mean += v;
    }
  r.mean /= f.width() * f.height();
  return r;
}

// The relative tolerance of one pixel's Y for a constant spectrum: the estimate is Σ over 8
// wavelengths × spp samples of L·ȳ(λ)/pdf(λ) in single precision (about 1e-6 relative each), or the
// exact ∫ȳ of a separable scene; 1e-4 leaves two orders of magnitude of room above that rounding.
constexpr double kRounding = 1e-4;

TEST(Furnace, AmbientOnWhiteLambertIsExactlyOne) {
  // L = k_a·E_a = 1·1 (every model adds k_a·E_a; Lambert has no other term without lights, and
  // Whitted's and Hall's recursive terms are zero for k_s = k_t = 0).
  for (const auto& alg : kAlgorithms) {
    const auto f = renderClean(furnace("{\"model\": \"lambert\", \"ka\": 1, \"kd\": 1}",
                                       "[{\"type\": \"ambient\", \"Ea\": 1}]", alg),
                               "ambient furnace / " + alg, 4);
    const YRange r = yRange(f);
    EXPECT_NEAR(r.min, 1.0, kRounding) << alg;
    EXPECT_NEAR(r.max, 1.0, kRounding) << alg;
  }
}

TEST(Furnace, PointLightAtTheCentreOfAWhiteLambertSphere) {
  // A point light of intensity I = R² at the centre, f(r) = 1/r² (attenuation [1, 0, 0]): every
  // point of the inside sees it along its normal, N·L = 1, so L = k_d·(N·L)·I·f(R) = 1.
  const std::string light = "[{\"type\": \"point\", \"position\": [0, 0, 0], \"I\": " + std::to_string(kR * kR) +
                            ", \"attenuation\": [1, 0, 0]}]";
  for (const auto& alg : kAlgorithms) {
    const auto f = renderClean(furnace("{\"model\": \"lambert\", \"kd\": 1}", light, alg), "point furnace / " + alg, 4);
    const YRange r = yRange(f);
    EXPECT_NEAR(r.min, 1.0, kRounding) << alg;
    EXPECT_NEAR(r.max, 1.0, kRounding) << alg;
  }
}

TEST(Furnace, EveryModelAtTheCentreLightGainsNothingOverItsPeak) {
  // Same point light. The camera ray and the light direction coincide at every hit (V = L = N), so
  // each model's highlight is at its peak: phong and blinn-phong k_s·1^m, opengl k_s·1^m, blinn
  // k_s·D(0)·G·F/(N·V) = k_s·F(0) with D(0) = 1, G = 1 (F(0) ≤ 1). So L ≤ k_d + k_s = 1.5 for the
  // local models, and the global models add nothing here (no k_t, and for Whitted/Hall the mirror
  // ray returns to the same sphere: see the next test for that series).
  const std::string light = "[{\"type\": \"point\", \"position\": [0, 0, 0], \"I\": " + std::to_string(kR * kR) +
                            ", \"attenuation\": [1, 0, 0]}]";
  for (const auto& m : everyModel("", "40", "0.3")) {
    // everyModel: lambert k_d = 0.8; the others k_d = 0.5, k_s = 0.5 (k_a has no ambient light here).
    const double kd = m.name == "lambert" ? 0.8 : 0.5, ks = m.name == "lambert" ? 0.0 : 0.5;
    const auto f = renderClean(furnace(m.json, light, "local"), "peak furnace / " + m.name, 4);
    const YRange r = yRange(f);
    EXPECT_LE(r.max, (kd + ks) * (1 + kRounding)) << m.name;
    EXPECT_GE(r.min, kd * (1 - kRounding)) << m.name;
  }
}

// The per-pixel ratio Y/Y₁ of a furnace to the same furnace with radiance exactly 1 everywhere
// (k_a = 1 under E_a = 1, nothing else), both without the wavelength skip, so that both films see the
// same wavelengths and weights at every pixel and sample: Y is then Σ w·L(λ) and Y₁ = Σ w, with the
// same weights w ≥ 0, and L(λ) ≤ B for every λ gives Y ≤ B·Y₁ exactly (up to float rounding,
// kRounding). Where L is constant over λ, Y = L·Y₁.
struct Ratio {
  double min = 1e300, max = -1e300;
};
Ratio ratioToUnit(const std::string& material, const std::string& lights, const std::string& alg,
                  const std::string& render, const std::string& what) {
  const std::string unitMaterial = "{\"model\": \"lambert\", \"ka\": 1, \"ior\": \"gold\"}";
  const auto f = renderClean(furnace(material, lights, alg, render), what, 4, false);
  const auto one = renderClean(furnace(unitMaterial, "[{\"type\": \"ambient\", \"Ea\": 1}]", alg, render),
                               what + " (unit)", 4, false);
  Ratio r;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      const double q = f.pixelXyz(x, y).y / one.pixelXyz(x, y).y;
      r.min = std::min(r.min, q);
      r.max = std::max(r.max, q);
    }
  return r;
}

TEST(Furnace, MirrorSeriesIsBoundedByTheGeometricSum) {
  // k_a = 1 under E_a = 1 and a mirror term k_s = 0.5, no diffuse light: Whitted's
  // L = k_a·E_a + k_s·L', L' the radiance the mirror ray brings back from the same sphere, so over
  // a tree of depth D L = Σ_{j=0}^{D} k_s^j ≤ k_a·E_a/(1 − k_s) = 2 (the geometric series;
  // threshold 0, so only max_depth cuts it), the same at every wavelength. Hall's reflected term
  // carries the Fresnel reflectance F_r(λ) ≤ 1 of gold as well, so the same sums bound it from above
  // and k_a·E_a = 1 from below.
  for (const char* alg : {"whitted", "hall"})
    for (int depth : {0, 1, 5, 40}) {
      const std::string what = fmt::format("mirror furnace / {} / depth {}", alg, depth);
      const Ratio r = ratioToUnit("{\"model\": \"phong\", \"ka\": 1, \"ks\": 0.5, \"m\": 40, \"ior\": \"gold\"}",
                                  "[{\"type\": \"ambient\", \"Ea\": 1}]", alg,
                                  "\"threshold\": 0, \"max_depth\": " + std::to_string(depth), what);
      double series = 0;
      for (int j = 0; j <= depth; ++j) series += std::pow(0.5, j);
      EXPECT_LE(r.max, 2.0 * (1 + kRounding)) << what;
      EXPECT_LE(r.max, series * (1 + kRounding)) << what;
      EXPECT_GE(r.min, 1.0 - kRounding) << what;
      if (std::string(alg) == "whitted") {
        EXPECT_NEAR(r.min, series, series * kRounding) << what;
        EXPECT_NEAR(r.max, series, series * kRounding) << what;
      }
    }
}

TEST(Furnace, EmissionAndAmbientWithAMirrorStayBelowTheSeriesLimit) {
  // L = (emission + k_a·E_a) + k_s·L' with emission = k_a·E_a = 0.25, k_s = 0.5, k_d = 1 (no light
  // reaches it but the ambient one): L ≤ 0.5/(1 − 0.5) = 1 in Whitted's and Hall's models
  // (Hall: F_r ≤ 1), and L = 0.5 in the local model.
  for (const auto& alg : kAlgorithms) {
    const std::string what = "emission furnace / " + alg;
    const Ratio r = ratioToUnit(
        "{\"model\": \"lambert\", \"ka\": 1, \"kd\": 1, \"ks\": 0.5, \"emission\": 0.25, \"ior\": \"gold\"}",
        "[{\"type\": \"ambient\", \"Ea\": 0.25}]", alg, "\"threshold\": 0, \"max_depth\": 64", what);
    EXPECT_LE(r.max, 1.0 * (1 + kRounding)) << what;
    EXPECT_GE(r.min, 0.5 * (1 - kRounding)) << what;
    if (alg == "local") {
      EXPECT_NEAR(r.max, 0.5, 0.5 * kRounding) << what;
    }
  }
}

}  // namespace
