// Hierarchical radiosity (spectral/radiosity/hierarchical.h): the furnace, the energy balance,
// agreement with the uniform progressive solve at the same finest edge, adaptive refinement.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "spectral/radiosity/elements.h"
#include "spectral/radiosity/solver.h"
#include "tests/radiosity/furnace.h"
#include "tests/support/scene_builder.h"

namespace spectral::radiosity {
namespace {

using V = Vec3;

void addCube(Scene& s, int m) { build::addInwardCube(s, m); }

void hierarchical(Scene& s, float finest, int levels, float eps, double threshold) {
  s.render.radiosity.solver = RadiositySolver::Hierarchical;
  s.render.radiosity.maxEdge = finest;
  s.render.radiosity.levels = levels;
  s.render.radiosity.bfEpsilon = eps;
  s.render.radiosity.threshold = static_cast<float>(threshold);
  s.render.radiosity.maxIterations = 100000;
}

// An open box (no front) of white walls, a red left wall, a block and a lamp under the ceiling.
Scene smallCornell() {
  Scene s;
  s.path = "small cornell";
  const int white = build::addMaterial(s, build::lambert(Spectrum::constant(0.75f), "white"));
  const int red = build::addMaterial(s, build::lambert(Spectrum::table({360, 600, 620, 830}, {0.05f, 0.05f, 0.6f, 0.6f}), "red"));
  addCube(s, white);
  s.shapes.erase(s.shapes.begin() + 3);  // open front
  s.shapes[3].material = red;            // left
  s.shapes.push_back(build::box(V(0.2f, 0, 0.2f), V(0.5f, 0.4f, 0.5f), white, "block"));
  Material lamp = build::lambert(Spectrum::constant(0.0f), "lamp");
  lamp.emission = Spectrum::constant(10.0f);
  s.shapes.push_back(build::quad(V(0.4f, 0.99f, 0.4f), V(0.2f, 0, 0), V(0, 0, 0.2f), build::addMaterial(s, lamp), "lamp"));
  return s;
}

// The area-weighted mean exitance of each shape's elements (front sides), at bin b.
std::vector<double> shapeMeans(const Scene& scene, const SolvedScene& r, int b) {
  std::vector<double> sum(scene.shapes.size(), 0.0), area(scene.shapes.size(), 0.0);
  for (size_t e = 0; e < r.mesh.elements.size(); ++e) {
    const Element& el = r.mesh.elements[e];
    if (el.shape < 0) continue;
    sum[static_cast<size_t>(el.shape)] += el.area * r.solution.B[2 * e][static_cast<size_t>(b)];
    area[static_cast<size_t>(el.shape)] += el.area;
  }
  for (size_t k = 0; k < sum.size(); ++k) sum[k] = area[k] > 0 ? sum[k] / area[k] : 0.0;
  return sum;
}

TEST(HierarchicalRadiosity, FurnaceGivesEOverOneMinusRho) {
  // The furnace is the hierarchy's hardest case: every link carries about the same power, so a
  // coarse link (its receiver's mean form factor applied to each of its leaves, which see their
  // neighbours more than the mean) errs by its share of the power. With ε small enough every
  // link reaches the leaves and the solution is the uniform one's; the error falls with ε.
  Scene s = test::spectralFurnace();
  double previous = 1e30;
  for (float eps : {1e-3f, 1e-4f, 1e-6f}) {
    hierarchical(s, 0.25f, 2, eps, 1e-8);
    const SolvedScene r = solveScene(s, 0);
    const double worst = test::worstFurnaceError(r.mesh, r.solution.B);
    std::printf("furnace (hierarchical, ε %g): worst relative error %.3g over %zu leaves, %llu links\n", eps, worst,
                r.mesh.elements.size(), static_cast<unsigned long long>(r.solution.stats.links));
    EXPECT_LT(worst, previous) << "ε " << eps;
    previous = worst;
  }
  // As for the uniform solvers (solver_test): the 0.1 %, the form factors' row-sum error
  // amplified by ρ/(1 − ρ) ≤ 9.
  EXPECT_LT(previous, 1e-3);
}

TEST(HierarchicalRadiosity, EnergyBalanceClosesToTheResidual) {
  Scene s = smallCornell();
  hierarchical(s, 0.125f, 2, 2e-5f, 1e-6);
  const SolvedScene r = solveScene(s, 0);
  for (const BinSpectrum& b : r.solution.B)
    for (float v : b) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f);
  const EnergyBalance& e = r.solution.energy;
  const double residual = r.solution.stats.residual;
  EXPECT_LT(residual, 1e-6);
  for (int b = 0; b < kBins; ++b) {
    const auto bb = static_cast<size_t>(b);
    ASSERT_GT(e.emitted[bb], 0.0f);
    // What was emitted was absorbed or escaped through the open front, up to the last sweep's
    // change (≤ 1e-6 of the emitted power) and float sums of 10⁵ terms (1e-5).
    EXPECT_NEAR((e.absorbed[bb] + e.escaped[bb]) / e.emitted[bb], 1.0, 2e-5) << "bin " << b;
    EXPECT_GT(e.escaped[bb], 0.05f * e.emitted[bb]);
  }
  // The sweeps of the last pass converge geometrically: each changes less than the one before.
  const auto& h = r.solution.stats.history;
  ASSERT_GE(h.size(), 6u);
  for (size_t k = h.size() - 4; k < h.size(); ++k) EXPECT_LT(h[k], h[k - 1]) << "sweep " << k;
}

TEST(HierarchicalRadiosity, AgreesWithTheUniformSolve) {
  // The uniform progressive solve at h = 0.25 and the hierarchy down to the same h from roots of
  // 1: the area means of every shape, per bin.
  Scene u = smallCornell();
  u.render.radiosity.maxEdge = 0.25f;
  u.render.radiosity.threshold = 1e-6f;
  u.render.radiosity.ambient = false;
  const SolvedScene ru = solveScene(u, 0);
  for (float eps : {1e-9f, 2e-5f}) {
    Scene h = smallCornell();
    hierarchical(h, 0.25f, 2, eps, 1e-6);
    const SolvedScene rh = solveScene(h, 0);
    double worst = 0.0;
    for (int b : {4, 12, 24}) {
      const auto mu = shapeMeans(u, ru, b), mh = shapeMeans(h, rh, b);
      for (size_t k = 0; k + 1 < mu.size(); ++k) {  // every shape but the lamp (emission only)
        ASSERT_GT(mu[k], 0.0) << u.shapes[k].name;
        worst = std::max(worst, std::fabs(mh[k] / mu[k] - 1.0));
      }
    }
    std::printf("ε %g: uniform %zu elements, hierarchical %zu leaves, %llu links; worst relative difference of a shape's "
                "mean exitance %.3g\n",
                eps, ru.mesh.elements.size(), rh.mesh.elements.size(), static_cast<unsigned long long>(rh.solution.stats.links),
                worst);
    // ε → 0: every link at the leaves, the same h; what is left is the two element layouts (the
    // grid's cells against the midpoint subdivision) and the residuals (measured 2026-12-21 at
    // h = 0.125: 0.14 %). At ε = 2e-5 the coarser links add their share (measured there: 1.5 %).
    EXPECT_LT(worst, eps < 1e-6f ? 0.005 : 0.03) << "ε " << eps;
  }
}

TEST(HierarchicalRadiosity, RefinesWhereThePowerIs) {
  // h = 1/8 from roots of 1: fewer leaves than the uniform mesh at h, of more than one size;
  // a smaller ε refines more.
  Scene h = smallCornell();
  hierarchical(h, 0.125f, 3, 2e-4f, 1e-4);
  const SolvedScene r = solveScene(h, 0);
  Scene u = smallCornell();
  u.render.radiosity.maxEdge = 0.125f;
  const size_t uniform = buildElements(u, u.render.radiosity).elements.size();
  std::printf("uniform mesh at h: %zu elements; hierarchy: %zu leaves, %llu links\n", uniform, r.mesh.elements.size(),
              static_cast<unsigned long long>(r.solution.stats.links));
  EXPECT_LT(r.mesh.elements.size(), uniform);
  float smallest = 1e30f, largest = 0.0f;
  for (const Element& e : r.mesh.elements)
    if (e.shape >= 0 && e.shape < 5) {
      smallest = std::min(smallest, e.area);
      largest = std::max(largest, e.area);
    }
  EXPECT_GE(largest, 4.0f * smallest);
  Scene f = smallCornell();
  hierarchical(f, 0.125f, 3, 2e-5f, 1e-4);
  EXPECT_GT(solveScene(f, 0).solution.stats.links, r.solution.stats.links);
}

}  // namespace
}  // namespace spectral::radiosity
