// spectral: the command line of the spectral renderer.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "run_app.h"
#include "commands.h"
#include "spectral/io/signal_cleanup.h"
#include "spectral/mpi/process_group.h"

int main(int argc, char** argv) {
  // SIGINT, SIGTERM, SIGHUP remove the temporaries of outputs being written (atomic_write.h).
  spectral::installSignalCleanup();
  // Under mpirun the processes share the work (spectral/mpi/process_group.h); a plain run is one.
  spectral::initProcessGroup(argc, argv);
  const spectral::ProcessGroup& group = spectral::processGroup();
  const std::string program = group.distributed() ? "spectral (" + group.label() + ")" : "spectral";
  CLI::App app{"spectral: a wavelength-sampled renderer of the classic illumination models"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "spectral 0.1.0");
  spectral::cli::registerCommands(app);
  const auto status = spectral::cli::runApp(app, program.c_str(), argc, argv);
  const int rc = status ? *status : spectral::cli::exitCode();
  // A rank that fails ends the whole job: the others must not wait for its tiles.
  if (rc == 1 && group.distributed()) spectral::abortProcessGroup(rc);
  spectral::finalizeProcessGroup();
  return rc;
}
