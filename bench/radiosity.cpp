// The radiosity solver on the measured Cornell box (refscenes/cornell_radiosity.json):
//   BM_FormFactorColumn/E     one column of form factors (every element side's view of the lamp's
//                             first element) at about E elements: pairs per second.
//   BM_Progressive/E/P        progressive refinement until the unshot power is below P per mille of
//                             the emitted power (10: 1 %, 1: 0.1 %), one solve per run, from the
//                             elements to the solution; counters: elements, shots, form-factor
//                             seconds, memory (elements + cached form-factor columns, MiB).
// Progressive refinement's columns are O(n) each and a solve to 0.1 % shoots O(n) of them, so its
// time grows as n²; BM_Hierarchical (below) is what scales past a few thousand elements.
#include <benchmark/benchmark.h>

#include <string>

#include "spectral/radiosity/elements.h"
#include "spectral/radiosity/form_factor.h"
#include "spectral/radiosity/solver.h"
#include "spectral/radiosity/visibility.h"
#include "spectral/scene/scene_loader.h"

namespace {

using namespace spectral;
using namespace spectral::radiosity;

Scene cornell(int elements) {
  Scene s = loadScene(std::string(SPECTRAL_SOURCE_DIR) + "/refscenes/cornell_radiosity.json");
  s.render.radiosity.elements = elements;
  return s;
}

void BM_FormFactorColumn(benchmark::State& state) {
  const Scene scene = cornell(static_cast<int>(state.range(0)));
  const ElementMesh mesh = buildElements(scene, scene.render.radiosity);
  const Visibility vis(mesh);
  size_t lamp = 0;
  for (size_t e = 0; e < mesh.elements.size(); ++e)
    if (mesh.emit[e][0][12] > 0.0f || mesh.emit[e][1][12] > 0.0f) {
      lamp = e;
      break;
    }
  const FormFactorOptions fo;
  for (auto _ : state) {
    double sum = 0.0;
    for (size_t j = 0; j < mesh.elements.size(); ++j)
      for (int t = 0; t < 2; ++t)
        if (mesh.active(j, t)) sum += elementFormFactor(mesh, j, t, lamp, 1, &vis, fo) + elementFormFactor(mesh, j, t, lamp, 0, &vis, fo);
    benchmark::DoNotOptimize(sum);
  }
  state.counters["elements"] = static_cast<double>(mesh.elements.size());
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(mesh.elements.size()) * 4);
}
BENCHMARK(BM_FormFactorColumn)->Arg(250)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);

void BM_Progressive(benchmark::State& state) {
  Scene scene = cornell(static_cast<int>(state.range(0)));
  scene.render.radiosity.threshold = static_cast<float>(state.range(1)) * 1e-3f;
  SolvedScene solved;
  for (auto _ : state) solved = solveScene(scene, 0);
  const SolveStats& st = solved.solution.stats;
  state.counters["elements"] = static_cast<double>(solved.mesh.elements.size());
  state.counters["shots"] = st.iterations;
  state.counters["ff_s"] = st.formFactorSeconds;
  state.counters["residual"] = st.residual;
  const double meshBytes = static_cast<double>(solved.mesh.elements.size() * (sizeof(Element) + sizeof(BinSpectrum) * 5) +
                                               solved.mesh.positions.size() * sizeof(Imath::V3f));
  state.counters["mem_MiB"] = (meshBytes + static_cast<double>(st.formFactors) * sizeof(float)) / (1 << 20);
}
BENCHMARK(BM_Progressive)
    ->Args({125, 10})
    ->Args({125, 1})
    ->Args({250, 10})
    ->Args({250, 1})
    ->Args({500, 10})
    ->Args({500, 1})
    ->Args({1000, 10})
    ->Args({1000, 1})
    ->Args({3200, 10})
    ->Args({3200, 1})
    ->Args({12800, 10})
    ->Args({12800, 1})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// BM_Hierarchical/E/P   hierarchical radiosity (hierarchical.h) with the finest edge of E uniform
//                       elements and bf_epsilon P·1e-6, to a sweep change of 1e-4: leaves, links,
//                       form-factor seconds, memory (nodes + links + form-factor cache, MiB).
void BM_Hierarchical(benchmark::State& state) {
  Scene scene = cornell(static_cast<int>(state.range(0)));
  scene.render.radiosity.solver = RadiositySolver::Hierarchical;
  scene.render.radiosity.threshold = 1e-4f;
  scene.render.radiosity.bfEpsilon = static_cast<float>(state.range(1)) * 1e-6f;
  SolvedScene solved;
  for (auto _ : state) solved = solveScene(scene, 0);
  const SolveStats& st = solved.solution.stats;
  state.counters["leaves"] = static_cast<double>(solved.mesh.elements.size());
  state.counters["links"] = static_cast<double>(st.links);
  state.counters["sweeps"] = st.iterations;
  state.counters["ff_s"] = st.formFactorSeconds;
  // Nodes ≈ 4/3 × leaves, each an element with ρ, E, B, G per side; a link 12 bytes; a cached
  // form factor 4 + 8 (key) + the hash table's node (≈ 32).
  const double nodes = 4.0 / 3.0 * static_cast<double>(solved.mesh.elements.size());
  state.counters["mem_MiB"] = (nodes * (sizeof(Element) + sizeof(BinSpectrum) * 8) + static_cast<double>(st.links) * 12.0 +
                               static_cast<double>(st.formFactors) * 44.0) / (1 << 20);
}
BENCHMARK(BM_Hierarchical)
    ->Args({3200, 20})
    ->Args({12800, 20})
    ->Args({12800, 5})
    ->Args({51200, 5})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
