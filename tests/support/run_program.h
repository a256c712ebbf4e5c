// Runs a built program of the toolkit through the shell and collects its exit status, standard
// output and standard error (for the CLI tests).
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace spectral::test {

struct Outcome {
  int status = -1;  // the exit status; -1 when the program did not exit normally
  std::string out, err;
};

// `command` is a shell command line (program and arguments, quoted as needed).
inline Outcome runProgram(const std::string& command) {
  static std::atomic<int> counter{0};
  Outcome r;
  const std::filesystem::path errFile =
      std::filesystem::temp_directory_path() /
      ("spectral_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".err");
  const std::string cmd = command + " 2>" + errFile.string();
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream in(errFile);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  std::filesystem::remove(errFile);
  return r;
}

}  // namespace spectral::test
