#include "process.h"

#include <fmt/format.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <poll.h>
#include <pthread.h>
#include <stdexcept>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "spectral/core/elapsed.h"

namespace spectral::compare {

std::string findOnPath(const std::string& program) {
  if (program.find('/') != std::string::npos) return access(program.c_str(), X_OK) == 0 ? program : "";
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "/usr/local/bin:/usr/bin:/bin";
  size_t start = 0;
  while (start <= p.size()) {
    size_t end = p.find(':', start);
    if (end == std::string::npos) end = p.size();
    // (Not `dir = "."`: g++ 12 warns falsely about that assignment, -Wrestrict, GCC PR 105329.)
    const std::string dir = end > start ? p.substr(start, end - start) : std::string(".");
    const std::string full = dir + "/" + program;
    struct stat st {};
    if (stat(full.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(full.c_str(), X_OK) == 0) return full;
    start = end + 1;
  }
  return "";
}

std::string resolveProgram(const std::string& program) {
  if (program.empty()) throw std::runtime_error("cannot run '': no program given");
  if (program.find('/') == std::string::npos) {
    const std::string exe = findOnPath(program);
    if (exe.empty()) throw std::runtime_error("cannot run '" + program + "': not found on PATH (is it installed?)");
    return exe;
  }
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(program, ec);
  const std::string exe = ec ? program : abs.string();
  struct stat st {};
  if (stat(exe.c_str(), &st) != 0)
    throw std::runtime_error("cannot run '" + program + "': " + (errno == ENOENT ? std::string("no such file")
                                                                                  : std::string(std::strerror(errno))));
  if (S_ISDIR(st.st_mode)) throw std::runtime_error("cannot run '" + program + "': it is a folder, not a program");
  if (!S_ISREG(st.st_mode) || access(exe.c_str(), X_OK) != 0)
    throw std::runtime_error("cannot run '" + program + "': not an executable file");
  return exe;
}

ProcessResult runProcess(const std::vector<std::string>& argv, const std::string& workingDir,
                         double timeoutSeconds) {
  if (argv.empty()) throw std::runtime_error("runProcess: empty argument vector");
  if (!(timeoutSeconds > 0.0))
    throw std::invalid_argument("runProcess: the time limit must be a positive number of seconds");
  const std::string exe = resolveProgram(argv[0]);

  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  // An extra pipe reports a failed exec (chdir or execv) to the parent.
  int errPipe[2];
  if (pipe2(errPipe, O_CLOEXEC) != 0) {
    close(fds[0]);
    close(fds[1]);
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  }
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  const auto t0 = std::chrono::steady_clock::now();
  // The signals stay blocked across fork until the child has reset their handlers: the parent's
  // (which remove the parent's temporaries, signal_cleanup.h) must never run in the child.
  sigset_t block, saved;
  sigemptyset(&block);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&block, sig);
  pthread_sigmask(SIG_BLOCK, &block, &saved);
  const pid_t pid = fork();
  if (pid != 0) pthread_sigmask(SIG_SETMASK, &saved, nullptr);
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    // Child: only async-signal-safe calls from here on.
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) signal(sig, SIG_DFL);
    sigprocmask(SIG_SETMASK, &saved, nullptr);  // (the child has one thread: sigprocmask is safe)
    setpgid(0, 0);
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    const int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, STDIN_FILENO);
    int err = 0;
    if (!workingDir.empty() && chdir(workingDir.c_str()) != 0) {
      err = errno;
    } else {
      execv(exe.c_str(), args.data());
      err = errno;
    }
    (void)!write(errPipe[1], &err, sizeof err);
    _exit(127);
  }
  close(fds[1]);
  close(errPipe[1]);

  ProcessResult r;
  int childErr = 0;
  if (read(errPipe[0], &childErr, sizeof childErr) == static_cast<ssize_t>(sizeof childErr)) {
    close(errPipe[0]);
    close(fds[0]);
    waitpid(pid, nullptr, 0);
    throw std::runtime_error("cannot run '" + exe + "' in '" + workingDir + "': " + std::strerror(childErr));
  }
  close(errPipe[0]);

  char buf[4096];
  bool open = true;
  while (open) {
    const double elapsed = secondsSince(t0);
    const double left = timeoutSeconds - elapsed;
    if (left <= 0) {
      r.timedOut = true;
      kill(-pid, SIGKILL);
      break;
    }
    pollfd pfd{fds[0], POLLIN, 0};
    const int n = poll(&pfd, 1, static_cast<int>(std::min(left * 1000.0, 200.0)) + 1);
    if (n < 0 && errno != EINTR) break;
    if (n > 0) {
      const ssize_t got = read(fds[0], buf, sizeof buf);
      if (got > 0) {
        r.output.append(buf, static_cast<size_t>(got));
      } else if (got == 0 || errno != EINTR) {
        open = false;
      }
    }
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.seconds = secondsSince(t0);
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

std::string toolkitProgram(const std::string& given, const std::string& name, const std::string& hint) {
  if (!given.empty()) return resolveProgram(given);
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path beside = self.parent_path() / name;
    if (::access(beside.c_str(), X_OK) == 0) return beside.string();
  }
  const std::string onPath = findOnPath(name);
  if (onPath.empty())
    throw std::runtime_error("the program " + name + " was found neither next to this program nor on PATH (" + hint + ")");
  return onPath;
}

void checkRun(const ProcessResult& pr, const std::filesystem::path& scenePath, const std::string& who, const std::string& program,
              const std::filesystem::path& image, double timeoutSeconds) {
  const std::string scene = scenePath.string();
  if (pr.timedOut) throw std::runtime_error(fmt::format("{}: {} did not finish within {} s", scene, who, timeoutSeconds));
  if (pr.exitCode == 0 && !std::filesystem::exists(image))
    throw std::runtime_error(fmt::format("{}: {} ({}) exited with status 0 but produced no image: expected '{}'", scene, who, program,
                                         image.string()));
  if (pr.exitCode != 0)
    throw std::runtime_error(fmt::format("{}: {} failed ({}):\n{}", scene, who,
                                         pr.signal ? fmt::format("ended by signal {} ({})", pr.signal, strsignal(pr.signal))
                                                   : fmt::format("exit {}", pr.exitCode),
                                         pr.output.size() > 4000 ? pr.output.substr(pr.output.size() - 4000) : pr.output));
}

std::string joinedArgv(const std::vector<std::string>& argv) {
  std::string args;
  for (const auto& a : argv) args += (args.empty() ? "" : " ") + a;
  return args;
}

}  // namespace spectral::compare
