// spectral: the command line of the spectral renderer.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "run_app.h"
#include "commands.h"
#include "spectral/io/signal_cleanup.h"

int main(int argc, char** argv) {
  // SIGINT, SIGTERM, SIGHUP remove the temporaries of outputs being written (atomic_write.h).
  spectral::installSignalCleanup();
  CLI::App app{"spectral: a wavelength-sampled renderer of the classic illumination models"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "spectral 0.1.0");
  spectral::cli::registerCommands(app);
  if (const auto status = spectral::cli::runApp(app, "spectral", argc, argv)) return *status;
  return spectral::cli::exitCode();
}
