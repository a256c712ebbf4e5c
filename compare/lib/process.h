// Runs a child program without a shell: an argument vector, a working directory, a time limit,
// and both output streams captured.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace spectral::compare {

struct ProcessResult {
  int exitCode = -1;      // the child's exit status, or -1 when it did not exit normally
  int signal = 0;         // the signal that ended it, if any
  bool timedOut = false;  // killed after the time limit
  std::string output;     // stdout and stderr, interleaved as they came
  double seconds = 0.0;   // wall-clock run time
};

// argv[0] with a slash is a path relative to the current folder (not to workingDir), else a name
// looked up on PATH. Throws std::runtime_error when the program cannot be started ("no such
// file", "not found on PATH", not executable), std::invalid_argument unless timeoutSeconds > 0.
ProcessResult runProcess(const std::vector<std::string>& argv, const std::string& workingDir,
                         double timeoutSeconds);

// The program runProcess would execute: a name with a slash is a path relative to the current
// folder, made absolute; any other name is looked up on PATH. Throws std::runtime_error naming
// it: "no such file", "not found on PATH (is it installed?)", a folder, not executable.
std::string resolveProgram(const std::string& program);

// One of this toolkit's programs (glref, spectral): `given` resolved when set, else the one built
// next to the running program, else `name` on PATH. Throws std::runtime_error naming it, with
// `hint` (how to build it) when it is found nowhere.
std::string toolkitProgram(const std::string& given, const std::string& name, const std::string& hint);

// An external renderer's run, checked: a time-out, a failure or a missing `image` (the file it
// must have written) throws std::runtime_error naming the scene, `who` ran and `program`, with
// the last 4000 characters of its output.
void checkRun(const ProcessResult& pr, const std::filesystem::path& scenePath, const std::string& who, const std::string& program,
              const std::filesystem::path& image, double timeoutSeconds);

// The argument vector as one line, separated by spaces (for reports and messages).
std::string joinedArgv(const std::vector<std::string>& argv);

// The full path of `program` found on PATH, or "" when it is not there.
std::string findOnPath(const std::string& program);

}  // namespace spectral::compare
