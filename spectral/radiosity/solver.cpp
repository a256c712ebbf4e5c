#include "solver.h"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "hierarchical.h"
#include "point_lights.h"
#include "spectral/core/elapsed.h"
#include "visibility.h"

namespace spectral::radiosity {
namespace {

using Clock = std::chrono::steady_clock;

double power(const BinSpectrum& b, float area) { return binIntegral(b) * area; }

}  // namespace

std::vector<BinSpectrum> directFirstBounce(const Scene& scene, const ElementMesh& mesh, const Visibility& vis) {
  std::vector<BinSpectrum> out(mesh.elements.size() * 2, BinSpectrum{});
  const PointLights lights(scene);
  if (lights.empty()) return out;
  const auto& rule = triangleRule(2);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, mesh.elements.size(), 64), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t e = r.begin(); e != r.end(); ++e) {
      const Element& el = mesh.elements[e];
      if (mesh.rho[e] == BinSpectrum{}) continue;
      const Imath::V3f a = mesh.positions[static_cast<size_t>(el.v[0])], b = mesh.positions[static_cast<size_t>(el.v[1])],
                       c = mesh.positions[static_cast<size_t>(el.v[2])];
      const float eps = 1e-4f * std::max(el.diameter, 1e-6f);
      auto visible = [&](const Imath::V3f& x, const Imath::V3f& dir, float distance) { return vis.visible(x, dir, distance, eps); };
      for (int side = 0; side < 2; ++side) {
        if (!mesh.active(e, side)) continue;
        const Imath::V3f n = side == 0 ? el.normal : -el.normal;
        BinSpectrum E{};
        for (const TrianglePoint& q : rule) {
          const Imath::V3f x = a + static_cast<float>(q.u) * (b - a) + static_cast<float>(q.v) * (c - a);
          const BinSpectrum Eq = lights.irradiance(x, n, visible);
          for (int bin = 0; bin < kBins; ++bin) E[static_cast<size_t>(bin)] += static_cast<float>(q.w) * Eq[static_cast<size_t>(bin)];
        }
        BinSpectrum& o = out[2 * e + static_cast<size_t>(side)];
        for (int bin = 0; bin < kBins; ++bin) o[static_cast<size_t>(bin)] = mesh.rho[e][static_cast<size_t>(bin)] * E[static_cast<size_t>(bin)];
      }
    }
  });
  return out;
}

namespace {

// F from every active side (j, t) to the side (i, s), into col (index 2j + t).
void formFactorColumn(const ElementMesh& mesh, size_t i, int s, const Visibility& vis, const FormFactorOptions& fo,
                      std::vector<float>& col) {
  col.assign(mesh.elements.size() * 2, 0.0f);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, mesh.elements.size(), 32), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t j = r.begin(); j != r.end(); ++j)
      for (int t = 0; t < 2; ++t)
        if (mesh.active(j, t)) col[2 * j + static_cast<size_t>(t)] = static_cast<float>(elementFormFactor(mesh, j, t, i, s, &vis, fo));
  });
}

void progressive(const ElementMesh& mesh, const Visibility& vis, const SolveOptions& opt, Solution& sol,
                 std::vector<BinSpectrum>& unshot, double emittedPower, Clock::time_point start) {
  const size_t sides = mesh.elements.size() * 2;
  std::vector<float> col;
  // Columns already computed, kept while they fit the budget (a side shoots many times).
  std::vector<std::vector<float>> cache(sides);
  size_t cachedBytes = 0;
  std::vector<double> absorbed(kBins, 0.0), escaped(kBins, 0.0);
  std::vector<double> sidePower(sides, 0.0);
  double unshotPower = 0.0;
  for (size_t k = 0; k < sides; ++k) {
    sidePower[k] = power(unshot[k], mesh.elements[k / 2].area);
    unshotPower += sidePower[k];
  }
  auto residual = [&] { return emittedPower > 0.0 ? std::max(0.0, unshotPower) / emittedPower : 0.0; };
  SolveStats& st = sol.stats;
  for (;;) {
    const double res = residual();
    st.history.push_back(res);
    st.residual = res;
    if (res < 0.01 && st.secondsTo1Percent < 0.0) st.secondsTo1Percent = secondsSince(start);
    if (res < 0.001 && st.secondsTo01Percent < 0.0) st.secondsTo01Percent = secondsSince(start);
    if (res < opt.threshold || st.iterations >= opt.maxIterations || emittedPower <= 0.0) break;
    const size_t shooter = static_cast<size_t>(std::max_element(sidePower.begin(), sidePower.end()) - sidePower.begin());
    if (!(sidePower[shooter] > 0.0)) break;
    const size_t i = shooter / 2;
    const int s = static_cast<int>(shooter % 2);
    if (!cache[shooter].empty()) {
      col = cache[shooter];
    } else {
      const auto ft = Clock::now();
      formFactorColumn(mesh, i, s, vis, opt.formFactors, col);
      st.formFactorSeconds += secondsSince(ft);
      st.formFactors += sides;
      if (cachedBytes + sides * sizeof(float) <= opt.cacheBytes) {
        cache[shooter] = col;
        cachedBytes += sides * sizeof(float);
      }
    }
    const BinSpectrum dB = unshot[shooter];
    unshot[shooter] = BinSpectrum{};
    unshotPower -= sidePower[shooter];
    sidePower[shooter] = 0.0;
    const double Ai = mesh.elements[i].area;
    std::vector<double> received(kBins, 0.0);
    for (size_t k = 0; k < sides; ++k) {
      const float F = col[k];
      if (!(F > 0.0f)) continue;
      const size_t j = k / 2;
      const double Aj = mesh.elements[j].area;
      BinSpectrum& u = unshot[k];
      BinSpectrum& b = sol.B[k];
      for (int bin = 0; bin < kBins; ++bin) {
        const auto bb = static_cast<size_t>(bin);
        const float in = F * dB[bb];  // irradiance-equivalent: exitance arriving, per unit area of j
        const float inc = mesh.rho[j][bb] * in;
        u[bb] += inc;
        b[bb] += inc;
        received[bb] += Aj * in;
        absorbed[bb] += Aj * (in - inc);
      }
      unshotPower -= sidePower[k];
      sidePower[k] = power(u, static_cast<float>(Aj));
      unshotPower += sidePower[k];
    }
    for (int bin = 0; bin < kBins; ++bin)
      escaped[static_cast<size_t>(bin)] += Ai * dB[static_cast<size_t>(bin)] - received[static_cast<size_t>(bin)];
    ++st.iterations;
    // Recompute the running sum now and then against drift.
    if (st.iterations % 256 == 0) {
      unshotPower = 0.0;
      for (double p : sidePower) unshotPower += p;
    }
  }
  for (int bin = 0; bin < kBins; ++bin) {
    const auto bb = static_cast<size_t>(bin);
    sol.energy.absorbed[bb] = static_cast<float>(absorbed[bb]);
    sol.energy.escaped[bb] = static_cast<float>(escaped[bb]);
    double u = 0.0;
    for (size_t k = 0; k < sides; ++k) u += mesh.elements[k / 2].area * static_cast<double>(unshot[k][bb]);
    sol.energy.unshot[bb] = static_cast<float>(u);
  }
  if (opt.ambient) {
    BinSpectrum rhoAvg{}, amb{};
    double area = 0.0;
    std::vector<double> rs(kBins, 0.0), us(kBins, 0.0);
    for (size_t k = 0; k < sides; ++k) {
      if (!mesh.active(k / 2, static_cast<int>(k % 2)) || !mesh.elements[k / 2].occluder) continue;
      const double A = mesh.elements[k / 2].area;
      area += A;
      for (int bin = 0; bin < kBins; ++bin) {
        rs[static_cast<size_t>(bin)] += A * mesh.rho[k / 2][static_cast<size_t>(bin)];
        us[static_cast<size_t>(bin)] += A * unshot[k][static_cast<size_t>(bin)];
      }
    }
    if (area > 0.0)
      for (int bin = 0; bin < kBins; ++bin) {
        const auto bb = static_cast<size_t>(bin);
        rhoAvg[bb] = static_cast<float>(rs[bb] / area);
        const double R = 1.0 / std::max(1e-6, 1.0 - rhoAvg[bb]);
        amb[bb] = static_cast<float>(R * us[bb] / area);
      }
    for (size_t k = 0; k < sides; ++k)
      for (int bin = 0; bin < kBins; ++bin)
        sol.ambient[k][static_cast<size_t>(bin)] =
            mesh.active(k / 2, static_cast<int>(k % 2)) ? mesh.rho[k / 2][static_cast<size_t>(bin)] * amb[static_cast<size_t>(bin)] : 0.0f;
  }
}

void matrixSolve(const ElementMesh& mesh, const Visibility& vis, const SolveOptions& opt, Solution& sol,
                 const std::vector<BinSpectrum>& E, double emittedPower) {
  std::vector<size_t> act;  // active sides
  for (size_t k = 0; k < mesh.elements.size() * 2; ++k)
    if (mesh.active(k / 2, static_cast<int>(k % 2))) act.push_back(k);
  const size_t n = act.size();
  if (n > kMaxMatrixSides)
    throw std::invalid_argument(fmt::format(
        "radiosity: render.radiosity.solver \"{}\" keeps the full form-factor matrix, for at most {} element sides; this scene has {} "
        "(use \"progressive\", or a larger max_edge)",
        radiositySolverName(opt.solver), kMaxMatrixSides, n));
  std::vector<float> F(n * n, 0.0f), col;  // F[row·n + c]: from side act[row] to side act[c]
  const auto ft = Clock::now();
  for (size_t c = 0; c < n; ++c) {
    formFactorColumn(mesh, act[c] / 2, static_cast<int>(act[c] % 2), vis, opt.formFactors, col);
    for (size_t r = 0; r < n; ++r) F[r * n + c] = col[act[r]];
  }
  SolveStats& st = sol.stats;
  st.formFactorSeconds = secondsSince(ft);
  st.formFactors = n * n;
  std::vector<BinSpectrum> prev(n);
  for (size_t r = 0; r < n; ++r) sol.B[act[r]] = E[act[r]];
  st.history.push_back(1.0);
  while (st.iterations < opt.maxIterations) {
    for (size_t r = 0; r < n; ++r) prev[r] = sol.B[act[r]];
    double change = 0.0;
    for (size_t r = 0; r < n; ++r) {
      const size_t j = act[r] / 2;
      std::array<double, kBins> g{};
      for (size_t c = 0; c < n; ++c) {
        const float f = F[r * n + c];
        if (f == 0.0f) continue;
        const BinSpectrum& src = opt.solver == RadiositySolver::Jacobi ? prev[c] : sol.B[act[c]];
        for (int bin = 0; bin < kBins; ++bin) g[static_cast<size_t>(bin)] += f * src[static_cast<size_t>(bin)];
      }
      BinSpectrum nb;
      for (int bin = 0; bin < kBins; ++bin) {
        const auto bb = static_cast<size_t>(bin);
        nb[bb] = E[act[r]][bb] + mesh.rho[j][bb] * static_cast<float>(g[bb]);
        change += std::fabs(nb[bb] - prev[r][bb]) * binWidth(bin) * mesh.elements[j].area;
      }
      sol.B[act[r]] = nb;
    }
    ++st.iterations;
    st.residual = emittedPower > 0.0 ? change / emittedPower : 0.0;
    st.history.push_back(st.residual);
    if (st.residual < opt.threshold) break;
  }
}

}  // namespace

Solution solve(const ElementMesh& mesh, const std::vector<BinSpectrum>& firstBounce, const Visibility& vis, const SolveOptions& opt) {
  if (opt.solver == RadiositySolver::Hierarchical)
    throw std::invalid_argument("radiosity: the hierarchical solver refines its own elements: call solveScene (hierarchical.h)");
  const auto start = Clock::now();
  const size_t sides = mesh.elements.size() * 2;
  Solution sol;
  sol.B.assign(sides, BinSpectrum{});
  sol.ambient.assign(sides, BinSpectrum{});
  std::vector<BinSpectrum> E(sides, BinSpectrum{});
  double emittedPower = 0.0;
  for (size_t k = 0; k < sides; ++k) {
    if (!mesh.active(k / 2, static_cast<int>(k % 2))) continue;
    for (int bin = 0; bin < kBins; ++bin) {
      const auto bb = static_cast<size_t>(bin);
      E[k][bb] = mesh.emit[k / 2][k % 2][bb] + (firstBounce.empty() ? 0.0f : firstBounce[k][bb]);
      sol.energy.emitted[bb] += mesh.elements[k / 2].area * E[k][bb];
    }
    emittedPower += power(E[k], mesh.elements[k / 2].area);
  }
  tbb::task_arena arena(opt.threads > 0 ? opt.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    if (opt.solver == RadiositySolver::Progressive) {
      sol.B = E;
      std::vector<BinSpectrum> unshot = E;
      progressive(mesh, vis, opt, sol, unshot, emittedPower, start);
    } else {
      matrixSolve(mesh, vis, opt, sol, E, emittedPower);
    }
  });
  sol.stats.seconds = secondsSince(start);
  for (const BinSpectrum& b : sol.B)
    for (float v : b)
      if (!std::isfinite(v) || v < 0.0f) throw std::runtime_error("radiosity: the solution has a non-finite or negative radiosity (a defect)");
  return sol;
}

SolvedScene solveScene(const Scene& scene, int threads) {
  const RadiositySettings& rs = scene.render.radiosity;
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  if (rs.solver == RadiositySolver::Hierarchical) {
    // The finest edge h from the settings as for the uniform elements, the roots at h·2^levels.
    const float h = buildElements(scene, rs).maxEdge;
    RadiositySettings coarse = rs;
    coarse.elements = 0;
    coarse.maxEdge = std::ldexp(h, rs.levels);
    const ElementMesh roots = buildElements(scene, coarse);
    const Visibility vis(roots);
    HierarchicalOptions ho;
    ho.finestEdge = h;
    ho.bfEpsilon = rs.bfEpsilon;
    ho.passes = rs.passes;
    ho.threshold = rs.threshold;
    ho.maxIterations = rs.maxIterations;
    SolvedScene out;
    arena.execute([&] { out = solveHierarchical(scene, roots, vis, ho); });
    return out;
  }
  SolvedScene out;
  out.mesh = buildElements(scene, rs);
  const Visibility vis(out.mesh);
  SolveOptions opt;
  opt.solver = scene.render.radiosity.solver;
  opt.threshold = scene.render.radiosity.threshold;
  opt.maxIterations = scene.render.radiosity.maxIterations;
  opt.ambient = scene.render.radiosity.ambient;
  opt.threads = threads;
  std::vector<BinSpectrum> fb;
  arena.execute([&] { fb = directFirstBounce(scene, out.mesh, vis); });
  out.solution = solve(out.mesh, fb, vis, opt);
  return out;
}

}  // namespace spectral::radiosity
