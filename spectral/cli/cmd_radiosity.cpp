// spectral radiosity SCENE -o SOLUTION.json [--threads N] [--quiet]
// Solves the scene's radiosity (render.radiosity; FORMAT.md) and writes the view-independent
// solution file (spectral/radiosity/solution_file.h), atomically.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "commands.h"
#include "spectral/radiosity/solution_file.h"
#include "spectral/radiosity/solver.h"
#include "spectral/render/renderer.h"
#include "spectral/scene/scene_loader.h"

namespace spectral::cli {
namespace {

struct RadiosityArgs {
  std::string scene, output;
  int threads = 0;
  bool quiet = false;
};

int runRadiosity(const RadiosityArgs& a) {
  AtomicWriteSet outputs;
  outputs.add(a.output);
  const Scene scene = loadScene(a.scene);
  const radiosity::SolvedScene solved = radiosity::solveScene(scene, a.threads);
  const radiosity::DisplaySolution d = radiosity::displaySolution(scene, solved.mesh, solved.solution);
  radiosity::writeSolution(a.output, d, &outputs);
  outputs.commit();
  if (!a.quiet) {
    const auto& st = solved.solution.stats;
    std::string extra;
    if (st.secondsTo1Percent >= 0.0)
      extra += fmt::format("; 1 % unshot at {:.2f} s", st.secondsTo1Percent);
    if (st.secondsTo01Percent >= 0.0) extra += fmt::format(", 0.1 % at {:.2f} s", st.secondsTo01Percent);
    if (scene.render.radiosity.solver == RadiositySolver::Hierarchical)
      extra += fmt::format("; {} links, {} passes", st.links, st.passes);
    std::fprintf(stderr, "%s\n",
                 fmt::format("radiosity: {} elements (max edge {:g}), {}: {} iterations, residual {:.3g}, {:.2f} s (form factors "
                             "{:.2f} s){}",
                             solved.mesh.elements.size(), solved.mesh.maxEdge, radiositySolverName(scene.render.radiosity.solver),
                             st.iterations, st.residual, st.seconds, st.formFactorSeconds, extra)
                     .c_str());
  }
  return 0;
}

}  // namespace

void addRadiosityCommand(CLI::App& app) {
  auto args = std::make_shared<RadiosityArgs>();
  CLI::App* cmd = app.add_subcommand("radiosity", "solve a scene's radiosity and write the view-independent solution file");
  cmd->add_option("scene", args->scene, "scene file (JSON)")->required();
  cmd->add_option("-o,--output", args->output, "solution file (JSON, FORMAT.md \"Radiosity solution file\")")->required();
  cmd->add_option("--threads", args->threads, fmt::format("threads, 0 (all) to {}", kMaxThreads))->check(CLI::Range(0, kMaxThreads));
  cmd->add_flag("-q,--quiet", args->quiet, "no summary");
  cmd->callback([args] {
    try {
      setExitCode(runRadiosity(*args));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "spectral: error: %s\n", e.what());
      setExitCode(1);
    }
  });
}

}  // namespace spectral::cli
