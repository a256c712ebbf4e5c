#include "commands.h"

#include <CLI/CLI.hpp>

namespace spectral::cli {
namespace {
int gExitCode = 0;
}
int exitCode() { return gExitCode; }
void setExitCode(int code) { gExitCode = code; }

void registerCommands(CLI::App& app) {
  (void)app;
  addColorCommand(app);
  addIorCommand(app);
  addRenderCommand(app);
  addInfoCommand(app);
  addRadiosityCommand(app);
}
}  // namespace spectral::cli
