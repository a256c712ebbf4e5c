// Each subcommand lives in its own cmd_<name>.cpp and registers itself here.
#pragma once
namespace CLI {
class App;
}

namespace spectral::cli {
void registerCommands(CLI::App& app);
// Set by a command's callback; main returns it.
int exitCode();
void setExitCode(int code);

void addColorCommand(CLI::App& app);
void addIorCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addInfoCommand(CLI::App& app);
void addRadiosityCommand(CLI::App& app);
}  // namespace spectral::cli
