// spectral: the command line of the spectral renderer.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "commands.h"
#include "spectral/io/signal_cleanup.h"

int main(int argc, char** argv) {
  // SIGINT, SIGTERM, SIGHUP remove the temporaries of outputs being written (atomic_write.h).
  spectral::installSignalCleanup();
  CLI::App app{"spectral: a wavelength-sampled renderer of the classic illumination models"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "spectral 0.1.0");
  spectral::cli::registerCommands(app);
  // CLI11 reports a misspelt command only as "A subcommand is required": name it, and the commands.
  if (argc > 1 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const CLI::App* c : app.get_subcommands([](CLI::App*) { return true; })) {
      known += (known.empty() ? "" : ", ") + c->get_name();
      found |= c->get_name() == argv[1];
    }
    if (!found) {
      std::fprintf(stderr, "%s: unknown command '%s' (expected one of: %s)\n", "spectral", argv[1], known.c_str());
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error exits 2 (CLI11's own codes are 100+).
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "spectral: error: %s\n", e.what());
    return 1;
  }
  return spectral::cli::exitCode();
}
