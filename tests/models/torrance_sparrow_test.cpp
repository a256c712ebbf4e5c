// The blinn (Torrance–Sparrow) model against a direct evaluation of k_s·D·G·F/(N·A)·I written
// out here from the formulas of Blinn 1977 (spectral/models/README.md, "Torrance–Sparrow highlight"), for the three
// distributions, dielectric and conductor Fresnel terms, over a grid of light and view
// directions. The reference Fresnel terms use other forms than the library: the angle form of
// the dielectric equations (Hecht, Optics, §4.6) and complex arithmetic for conductors.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "spectral/color/ior_catalog.h"
#include "spectral/models/local_model.h"

using namespace spectral;

namespace {

constexpr double kPi = std::numbers::pi;

struct V {
  double x, y, z;
};
double dot(const V& a, const V& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V unit(const V& a) {
  const double l = std::sqrt(dot(a, a));
  return {a.x / l, a.y / l, a.z / l};
}
V dir(double thetaDeg, double phiDeg) {
  const double t = thetaDeg * kPi / 180, p = phiDeg * kPi / 180;
  return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}

double refD(MicrofacetDistribution d, double cosA, double m) {
  const double a = std::acos(std::min(cosA, 1.0));
  switch (d) {
    case MicrofacetDistribution::Gaussian: return std::exp(-(a / m) * (a / m));
    case MicrofacetDistribution::Beckmann: {
      const double t = std::tan(a);
      return std::exp(-(t * t) / (m * m)) / std::pow(std::cos(a), 4);
    }
    case MicrofacetDistribution::TrowbridgeReitz: {
      const double c = std::cos(a);
      return std::pow(m * m / (c * c * (m * m - 1) + 1), 2);
    }
  }
  return 0;
}

double refFresnelDielectric(double cosI, double n) {  // from air (n1 = 1)
  const double ti = std::acos(std::min(cosI, 1.0));
  const double tt = std::asin(std::sin(ti) / n);
  if (ti < 1e-9) return std::pow((n - 1) / (n + 1), 2);
  const double s = std::sin(ti - tt) / std::sin(ti + tt), p = std::tan(ti - tt) / std::tan(ti + tt);
  return 0.5 * (s * s + p * p);
}
double refFresnelConductor(double cosI, double n, double k) {
  const std::complex<double> eta(n, k);
  const double c = std::min(cosI, 1.0), s2 = 1 - c * c;
  const std::complex<double> root = std::sqrt(eta * eta - s2);
  const std::complex<double> rs = (c - root) / (c + root);
  const std::complex<double> rp = (eta * eta * c - root) / (eta * eta * c + root);
  return 0.5 * (std::norm(rs) + std::norm(rp));
}

}  // namespace

TEST(TorranceSparrow, MatchesADirectEvaluation) {
  const MicrofacetDistribution dists[] = {MicrofacetDistribution::Gaussian, MicrofacetDistribution::Beckmann,
                                          MicrofacetDistribution::TrowbridgeReitz};
  const double roughness[] = {0.1, 0.3, 0.7};
  struct Iface {
    double n, k;
  };
  const Iface ifaces[] = {{1.5, 0.0}, {2.4, 0.0}, {4.0, 0.0}, {0.27, 2.78} /* gold-like */, {1.2, 7.0} /* aluminium-like */};
  int checked = 0;
  for (auto d : dists)
    for (double m : roughness)
      for (const auto& f : ifaces)
        for (double ta : {0.0, 30.0, 60.0, 80.0})
          for (double tl : {10.0, 45.0, 75.0})
            for (double dphi : {180.0, 150.0, 90.0}) {
              const V A = dir(ta, 0), L = dir(tl, dphi), N{0, 0, 1};
              SurfaceCoefficients<4> c;
              c.kd = SampledSpectrum<4>(0.0f);
              c.ks = SampledSpectrum<4>(std::array<float, 4>{0.2f, 0.5f, 0.8f, 1.0f});
              c.n = SampledSpectrum<4>(static_cast<float>(f.n));
              c.k = SampledSpectrum<4>(static_cast<float>(f.k));
              c.conductor = f.k > 0;
              const auto ctx = ShadingContext::make({0, 0, 1}, Imath::V3f(float(A.x), float(A.y), float(A.z)).normalized())
                                   .withLight(Imath::V3f(float(L.x), float(L.y), float(L.z)).normalized());
              const SampledSpectrum<4> I(std::array<float, 4>{1.0f, 2.0f, 0.5f, 3.0f});
              const auto got = localLightTerm(BlinnModel{d, static_cast<float>(m)}, c, ctx, I);

              const V H = unit({L.x + A.x, L.y + A.y, L.z + A.z});
              const double NH = dot(N, H), NA = dot(N, A), NL = dot(N, L), AH = dot(A, H);
              const double D = refD(d, NH, m);
              const double G = std::min({1.0, 2 * NH * NA / AH, 2 * NH * NL / AH});
              const double F = f.k > 0 ? refFresnelConductor(AH, f.n, f.k) : refFresnelDielectric(AH, f.n);
              for (int i = 0; i < 4; ++i) {
                const double expected = c.ks[i] * D * G * F / NA * I[i];
                // Float evaluation of the same formulas: a few 1e-6 relative, more where D is
                // steep (Beckmann at m = 0.1 changes by e^(−tan²/m²)); 1e-4 covers both.
                EXPECT_NEAR(got[i], expected, 1e-4 * expected + 1e-7)
                    << "D " << int(d) << " m " << m << " n " << f.n << " k " << f.k << " θa " << ta << " θl " << tl
                    << " Δφ " << dphi;
              }
              ++checked;
            }
  EXPECT_EQ(checked, 3 * 3 * 5 * 4 * 3 * 3);
}

TEST(TorranceSparrow, FacetsAlongTheNormalGiveDOfOne) {
  // Blinn's normalisation: D = 1 at α = 0 for every choice, so at the mirror configuration the
  // highlight is k_s·G·F/(N·A)·I with G = 1.
  for (auto d : {MicrofacetDistribution::Gaussian, MicrofacetDistribution::Beckmann, MicrofacetDistribution::TrowbridgeReitz})
    for (float m : {0.05f, 0.3f, 1.0f}) EXPECT_FLOAT_EQ(microfacetD(d, 1.0f, m), 1.0f);
  EXPECT_EQ(microfacetD(MicrofacetDistribution::Beckmann, 0.0f, 0.3f), 0.0f);
  EXPECT_EQ(microfacetD(MicrofacetDistribution::Gaussian, -0.5f, 0.3f), 0.0f);
}

TEST(TorranceSparrow, SpectralFresnelFromTheMaterialsIor) {
  // Gold's n(λ), k(λ) make F, and so the highlight, rise from blue to red.
  Material gold;
  gold.model = BlinnModel{};  // Beckmann, roughness 0.3
  gold.ks = Spectrum::constant(1.0f);
  gold.ior = parseIorSpec("gold");
  gold.hasIor = true;
  SampledWavelengths<4> w;
  w.lambda = {450.0f, 520.0f, 600.0f, 700.0f};
  w.pdf = {1, 1, 1, 1};
  const auto c = SurfaceCoefficients<4>::at(gold, w);
  EXPECT_TRUE(c.conductor);
  const auto ctx = ShadingContext::make({0, 0, 1}, Imath::V3f(0.3f, 0, 1).normalized()).withLight(Imath::V3f(-0.3f, 0, 1).normalized());
  const auto L = localLightTerm(gold.model, c, ctx, SampledSpectrum<4>(1.0f));
  EXPECT_LT(L[0], L[2]);
  EXPECT_LT(L[2], L[3]);
  for (int i = 0; i < 4; ++i) {
    const double F = refFresnelConductor(ctx.A.dot(ctx.H()), gold.ior.n(w.lambda[i]), gold.ior.k(w.lambda[i]));
    const double expected = F * 1.0 /*D*/ * 1.0 /*G*/ / ctx.NdotA();
    EXPECT_NEAR(L[i], expected, 1e-4 * expected);
  }
}
