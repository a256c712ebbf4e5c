// Running the built `spectral` and `compare` programs in a scratch folder: files in, exit status
// and stderr out, and a snapshot of every file below the folder (path → bytes) to show that a run
// left nothing behind and changed nothing.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace robustness {

namespace fs = std::filesystem;

// $ROBUSTNESS_SPECTRAL runs the tests on another build of `spectral` (e.g. to see them fail on
// the code before a fix); by default the one built beside the tests.
inline const std::string kSpectral = std::getenv("ROBUSTNESS_SPECTRAL") ? std::getenv("ROBUSTNESS_SPECTRAL")
                                                                        : std::string(SPECTRAL_BINARY_DIR) + "/bin/spectral";
inline const std::string kCompare = std::string(SPECTRAL_BINARY_DIR) + "/bin/compare";

inline std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void writeBytes(const fs::path& p, const std::string& bytes) {
  if (!p.parent_path().empty()) fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << bytes;
}

// Every regular file below dir (symbolic links not followed), by relative path, with its bytes.
inline std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    if (it->is_symlink()) continue;
    if (it->is_regular_file()) files[fs::relative(it->path(), dir).string()] = readBytes(it->path());
    else if (it->is_directory()) files[fs::relative(it->path(), dir).string() + "/"] = "";
  }
  return files;
}

struct RunResult {
  int status = -1;  // exit status; -1 when the program did not exit normally
  std::string err, out;
};

// Runs "program args" through the shell in folder cwd (killed after 120 s); stderr is captured in
// errFile and stdout beside it in errFile + ".out" (give a path outside cwd).
inline RunResult runIn(const fs::path& cwd, const std::string& program, const std::string& args,
                       const fs::path& errFile) {
  const fs::path outFile = errFile.string() + ".out";
  const std::string cmd = "cd '" + cwd.string() + "' && timeout -s KILL 120 '" + program + "' " + args +
                          " </dev/null >'" + outFile.string() + "' 2>'" + errFile.string() + "'";
  const int st = std::system(cmd.c_str());
  RunResult r;
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.err = readBytes(errFile);
  r.out = readBytes(outFile);
  return r;
}

}  // namespace robustness
