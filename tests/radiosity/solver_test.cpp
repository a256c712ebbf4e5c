// The radiosity solver (spectral/radiosity/solver.h): the furnace, energy conservation, the
// progressive residual, progressive against Gauss–Seidel and Jacobi, first bounce of a point
// light, and stress geometry (no NaN, no negative radiosity).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "spectral/radiosity/elements.h"
#include "spectral/radiosity/solver.h"
#include "spectral/radiosity/visibility.h"
#include "tests/radiosity/furnace.h"
#include "tests/support/scene_builder.h"

namespace spectral::radiosity {
namespace {

using V = Vec3;

void addCube(Scene& s, int m) { build::addInwardCube(s, m); }

SolveOptions options(RadiositySolver solver, double threshold) {
  SolveOptions o;
  o.solver = solver;
  o.threshold = threshold;
  o.maxIterations = 1000000;
  o.ambient = false;
  return o;
}

struct Solved {
  ElementMesh mesh;
  Solution sol;
};
Solved run(const Scene& scene, const SolveOptions& o) {
  Solved r;
  r.mesh = buildElements(scene, scene.render.radiosity);
  const Visibility vis(r.mesh);
  r.sol = solve(r.mesh, directFirstBounce(scene, r.mesh, vis), vis, o);
  return r;
}

void expectFiniteNonNegative(const Solution& sol) {
  for (const BinSpectrum& b : sol.B)
    for (float v : b) {
      ASSERT_TRUE(std::isfinite(v));
      ASSERT_GE(v, 0.0f);
    }
}

TEST(RadiositySolver, FurnaceGivesEOverOneMinusRhoPerWavelength) {
  // ρ(λ) from 0.2 to 0.9 and L_e(λ) from 2 to 0.5 over 360–830 nm, the same on every face.
  Scene s = test::spectralFurnace();
  s.render.radiosity.maxEdge = 0.25f;
  for (RadiositySolver solver : {RadiositySolver::Progressive, RadiositySolver::GaussSeidel}) {
    const Solved r = run(s, options(solver, 1e-6));
    const double worst = test::worstFurnaceError(r.mesh, r.sol.B);
    std::printf("furnace (%s): worst relative error %.3g over %zu elements × %d bins\n",
                solver == RadiositySolver::Progressive ? "progressive" : "gauss-seidel", worst, r.mesh.elements.size(), kBins);
    // The issue asks 0.1 %. At ρ = 0.9 the closed cube's form-factor error (row sums within 1e-4,
    // form_factor_test) is amplified by ρ/(1 − ρ) = 9: ≤ 1e-3.
    EXPECT_LT(worst, 1e-3);
  }
}

TEST(RadiositySolver, EnergyIsConservedAndTheResidualFalls) {
  // An open box (no top) with an emitting quad inside: power escapes through the opening.
  Scene s;
  s.path = "open box";
  const int white = build::addMaterial(s, build::lambert(Spectrum::constant(0.8f), "white"));
  addCube(s, white);
  s.shapes.erase(s.shapes.begin() + 1);  // no top
  Material lamp = build::lambert(Spectrum::constant(0.3f), "lamp");
  lamp.emission = Spectrum::blackbody(4000.0f);
  s.shapes.push_back(build::quad(V(0.3f, 0.2f, 0.3f), V(0.4f, 0, 0), V(0, 0, 0.4f), build::addMaterial(s, lamp), "lamp"));
  s.render.radiosity.maxEdge = 0.2f;
  const Solved r = run(s, options(RadiositySolver::Progressive, 1e-5));
  expectFiniteNonNegative(r.sol);
  const EnergyBalance& e = r.sol.energy;
  for (int b = 0; b < kBins; ++b) {
    const auto bb = static_cast<size_t>(b);
    if (e.emitted[bb] <= 0.0f) continue;
    // emitted = absorbed + escaped + still unshot (float sums of a few thousand terms: 1e-5).
    EXPECT_NEAR((e.absorbed[bb] + e.escaped[bb] + e.unshot[bb]) / e.emitted[bb], 1.0, 1e-5) << "bin " << b;
    EXPECT_GT(e.escaped[bb], 0.05f * e.emitted[bb]);  // the opening lets light out
    EXPECT_LT(e.unshot[bb], 1e-4f * e.emitted[bb]);
  }
  // The residual falls at every shot (ρ ≤ 0.8 and row sums ≤ 1 + 1e-4: each shot removes more
  // unshot power than it adds).
  const auto& h = r.sol.stats.history;
  ASSERT_GT(h.size(), 10u);
  for (size_t k = 1; k < h.size(); ++k) EXPECT_LE(h[k], h[k - 1] * (1.0 + 1e-9)) << "shot " << k;
  EXPECT_LT(h.back(), 1e-5);
}

TEST(RadiositySolver, ClosedBoxLetsNothingEscape) {
  Scene s;
  s.path = "closed box";
  const int white = build::addMaterial(s, build::lambert(Spectrum::constant(0.7f), "white"));
  addCube(s, white);
  Material lamp = build::lambert(Spectrum::constant(0.0f), "lamp");
  lamp.emission = Spectrum::constant(1.0f);
  s.shapes.push_back(build::quad(V(0.4f, 0.9f, 0.4f), V(0.2f, 0, 0), V(0, 0, 0.2f), build::addMaterial(s, lamp), "lamp"));
  s.render.radiosity.maxEdge = 0.25f;
  const Solved r = run(s, options(RadiositySolver::Progressive, 1e-6));
  const EnergyBalance& e = r.sol.energy;
  // Escaped: the form factors' error alone (row sums within 1e-4, form_factor_test), over the
  // 1/(1 − ρ) ≈ 3.3 bounces: below 5e-4 of the emitted power.
  for (int b = 0; b < kBins; ++b) EXPECT_LT(std::fabs(e.escaped[static_cast<size_t>(b)]), 5e-4f * e.emitted[static_cast<size_t>(b)]);
}

TEST(RadiositySolver, ProgressiveGaussSeidelAndJacobiAgree) {
  // A Cornell-like box: coloured walls, a lamp under the ceiling (one-sided area light, no
  // stand-in), a block, and a point light's first bounce.
  Scene s;
  s.path = "small cornell";
  const int white = build::addMaterial(s, build::lambert(Spectrum::constant(0.75f), "white"));
  const int red = build::addMaterial(s, build::lambert(Spectrum::table({360, 600, 620, 830}, {0.05f, 0.05f, 0.6f, 0.6f}), "red"));
  addCube(s, white);
  s.shapes[4].material = red;
  s.shapes.push_back(build::box(V(0.2f, 0, 0.2f), V(0.5f, 0.4f, 0.5f), white, "block"));
  s.lights.push_back(build::quadAreaLight(V(0.4f, 0.99f, 0.4f), V(0, 0, 0.2f), V(0.2f, 0, 0), Spectrum::constant(10.0f), 4));
  s.lights.push_back(build::pointLight(V(0.8f, 0.8f, 0.8f), Spectrum::constant(0.2f)));
  s.render.radiosity.maxEdge = 0.25f;
  const Solved p = run(s, options(RadiositySolver::Progressive, 1e-6));
  const Solved g = run(s, options(RadiositySolver::GaussSeidel, 1e-7));
  const Solved j = run(s, options(RadiositySolver::Jacobi, 1e-7));
  expectFiniteNonNegative(p.sol);
  double worstG = 0.0, worstJ = 0.0, peak = 0.0;
  for (const BinSpectrum& b : g.sol.B) peak = std::max(peak, static_cast<double>(*std::max_element(b.begin(), b.end())));
  for (size_t k = 0; k < p.sol.B.size(); ++k)
    for (int b = 0; b < kBins; ++b) {
      const auto bb = static_cast<size_t>(b);
      worstG = std::max(worstG, std::fabs(p.sol.B[k][bb] - g.sol.B[k][bb]) / peak);
      worstJ = std::max(worstJ, std::fabs(j.sol.B[k][bb] - g.sol.B[k][bb]) / peak);
    }
  std::printf("progressive vs gauss-seidel %.3g, jacobi vs gauss-seidel %.3g (of the peak radiosity); %d shots, %d / %d sweeps\n",
              worstG, worstJ, p.sol.stats.iterations, g.sol.stats.iterations, j.sol.stats.iterations);
  // The same form factors; each solve stopped at a residual ≤ 1e-6 of the emitted power.
  EXPECT_LT(worstG, 1e-4);
  EXPECT_LT(worstJ, 1e-4);
  EXPECT_LT(g.sol.stats.iterations, j.sol.stats.iterations);  // Gauss–Seidel converges faster
}

TEST(RadiositySolver, PointLightFirstBounce) {
  // A small quad 1 below a point light of I = 3: E = I/r² = 3 at its centre, cos θ ≥ 0.99995 over
  // it; B = ρ·E = 1.5 (exitance).
  Scene s;
  s.path = "first bounce";
  const int grey = build::addMaterial(s, build::lambert(Spectrum::constant(0.5f), "grey"));
  s.shapes.push_back(build::quad(V(-0.005f, 0, -0.005f), V(0, 0, 0.01f), V(0.01f, 0, 0), grey, "patch"));
  s.lights.push_back(build::pointLight(V(0, 1, 0), Spectrum::constant(3.0f)));
  s.render.radiosity.maxEdge = 1.0f;
  const Solved r = run(s, options(RadiositySolver::Progressive, 1e-6));
  for (size_t e = 0; e < r.mesh.elements.size(); ++e) {
    EXPECT_NEAR(r.sol.B[2 * e][10], 1.5f, 1.5f * 1e-4f);
    EXPECT_EQ(r.sol.B[2 * e + 1][10], 0.0f);  // the back side sees no light
  }
}

TEST(RadiositySolver, StressSliversTouchingInterpenetratingAndBoundaryEmitters) {
  Scene s;
  s.path = "stress";
  const int white = build::addMaterial(s, build::lambert(Spectrum::constant(0.6f), "white"));
  Material lamp = build::lambert(Spectrum::constant(0.5f), "lamp");
  lamp.emission = Spectrum::constant(5.0f);
  const int lampM = build::addMaterial(s, lamp);
  addCube(s, white);
  // Slivers: a fan of needle triangles (aspect up to 10⁵).
  Shape sl;
  sl.type = sl.sourceType = ShapeType::Mesh;
  sl.material = white;
  sl.name = "slivers";
  sl.positions = {V(0.1f, 0.5f, 0.5f), V(0.9f, 0.5f, 0.5f), V(0.9f, 0.5f, 0.50001f), V(0.9f, 0.50001f, 0.5f), V(0.5f, 0.5f, 0.5f)};
  sl.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {4, 1, 2}, {0, 4, 4}};
  s.shapes.push_back(sl);
  // Two quads crossing each other (interpenetrating) and one lying on the floor (touching, coplanar).
  s.shapes.push_back(build::quad(V(0.2f, 0.1f, 0.3f), V(0.6f, 0, 0), V(0, 0.6f, 0.2f), white, "cross a"));
  s.shapes.push_back(build::quad(V(0.2f, 0.1f, 0.5f), V(0.6f, 0, 0), V(0, 0.6f, -0.2f), white, "cross b"));
  s.shapes.push_back(build::quad(V(0.1f, 0, 0.1f), V(0, 0, 0.3f), V(0.3f, 0, 0), white, "on the floor"));
  // An emitter on a patch boundary: across the edge between the back wall and the floor, and one
  // sharing the floor's plane.
  s.shapes.push_back(build::quad(V(0.3f, 0, 0), V(0.4f, 0, 0), V(0, 0.3f, 0.3f), lampM, "lamp at the edge"));
  s.shapes.push_back(build::quad(V(0.6f, 0, 0.6f), V(0, 0, 0.3f), V(0.3f, 0, 0), lampM, "lamp on the floor"));
  // A point light on a wall.
  s.lights.push_back(build::pointLight(V(0.5f, 0.5f, 1.0f), Spectrum::constant(1.0f)));
  s.render.radiosity.maxEdge = 0.34f;
  for (RadiositySolver solver : {RadiositySolver::Progressive, RadiositySolver::Jacobi}) {
    const Solved r = run(s, options(solver, 1e-3));
    expectFiniteNonNegative(r.sol);
    EXPECT_GT(r.sol.B[0][10], 0.0f);
  }
  // The hierarchy splits the same slivers and crossing quads further (hierarchical.h).
  s.render.radiosity.solver = RadiositySolver::Hierarchical;
  s.render.radiosity.levels = 2;
  const SolvedScene h = solveScene(s, 0);
  expectFiniteNonNegative(h.solution);
  EXPECT_GT(h.mesh.elements.size(), 0u);
}

}  // namespace
}  // namespace spectral::radiosity
