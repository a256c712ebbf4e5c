// What the main() of both programs (spectral, compare) does around CLI11: a misspelt command is
// named with the list of commands (CLI11 says only "A subcommand is required"), --help and
// --version exit 0, every usage error exits 2 (CLI11's own codes are 100+), and an error thrown
// by a command is printed as "PROGRAM: error: …" with exit 1.
#pragma once
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <optional>
#include <string>

namespace spectral::cli {

// Parses argv and runs the chosen command; the exit status when main() must return it now
// (usage, help, error), nullopt when the command ran to its end.
inline std::optional<int> runApp(CLI::App& app, const char* program, int argc, char** argv) {
  if (argc > 1 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const CLI::App* c : app.get_subcommands([](CLI::App*) { return true; })) {
      known += (known.empty() ? "" : ", ") + c->get_name();
      found |= c->get_name() == argv[1];
    }
    if (!found) {
      std::fprintf(stderr, "%s: unknown command '%s' (expected one of: %s)\n", program, argv[1], known.c_str());
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 1;
  }
  return std::nullopt;
}

}  // namespace spectral::cli
