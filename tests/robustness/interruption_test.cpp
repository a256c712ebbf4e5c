// `spectral render` interrupted by SIGINT or SIGTERM at random moments of its render and write
// phases, with a linear EXR, a PNG and a spectral EXR (471 bins) that a previous run left.
//
// What the implementation guarantees (spectral/io/atomic_write.h): the outputs are written to
// temporaries, and renamed into place only when all are written, with the signals held during the
// renames. So after any SIGINT/SIGTERM the folder holds no temporary, and the set of outputs is
// either entirely the previous run's or entirely the new run's, byte for byte. Each trial asserts
// exactly that, and that the process ends within a bounded wait. The moments are drawn from a fixed
// seed over the measured duration of an uninterrupted run (a trial that lands after the end, or
// during the renames, whose signal is held, has the new set), alternating the two signals.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "cli_harness.h"

extern char** environ;

namespace {

using namespace robustness;
using Clock = std::chrono::steady_clock;

const char* kScene = R"({"camera": {"position": [0, 1, -5], "look_at": [0, 1, 0], "up": [0, 1, 0], "fov": 40,
            "resolution": [96, 96]},
 "materials": {"red": {"model": "phong", "kd": {"rgb": [0.5, 0.1, 0.1]}, "ks": 0.3, "m": 40}},
 "lights": [{"type": "ambient", "Ea": {"illuminant": "D65", "scale": 0.05}},
            {"type": "point", "position": [2, 4, -3], "I": {"blackbody": 3200, "scale": 20}}],
 "objects": [{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "red"},
             {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": {"kd": 0.8}}],
 "render": {"wavelengths": 8, "spp": 2}})";

const std::vector<std::string> kOutputs{"out.exr", "out.png", "out_s.exr"};

std::vector<std::string> argvFor(int seed) {
  return {kSpectral, "render", "scene.json", "-o", "out.exr", "--png", "out.png", "--spectral-exr", "out_s.exr",
          "--spectral-bins", "471", "--threads", "2", "--seed", std::to_string(seed), "--quiet"};
}

// Starts the program in dir with stdout and stderr discarded.
pid_t start(const fs::path& dir, const std::vector<std::string>& args) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  std::vector<char*> av;
  for (const auto& a : args) av.push_back(const_cast<char*>(a.c_str()));
  av.push_back(nullptr);
  const fs::path old = fs::current_path();
  fs::current_path(dir);  // the child inherits it (this test is single-threaded)
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, av[0], &fa, nullptr, av.data(), environ);
  fs::current_path(old);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

// Waits up to limit for pid; kills it (SIGKILL) and returns false if it is still running then.
bool waitFor(pid_t pid, std::chrono::milliseconds limit, int* status) {
  const auto end = Clock::now() + limit;
  while (Clock::now() < end) {
    const pid_t r = waitpid(pid, status, WNOHANG);
    if (r == pid) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  waitpid(pid, status, 0);
  return false;
}

std::map<std::string, std::string> outputsIn(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& o : kOutputs) m[o] = readBytes(dir / o);
  return m;
}

TEST(Interruption, OutputsAreAllPreviousOrAllNewAndNoTemporaryRemains) {
  ASSERT_TRUE(fs::exists(kSpectral)) << kSpectral << " is missing: build it first";
  const fs::path dir = fs::temp_directory_path() / ("spectral_interrupt_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  writeBytes(dir / "scene.json", kScene);

  // The new run's outputs (seed 2), and the time an uninterrupted run takes.
  int status = 0;
  const auto t0 = Clock::now();
  pid_t pid = start(dir, argvFor(2));
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(waitFor(pid, std::chrono::seconds(60), &status));
  const double first = std::chrono::duration<double>(Clock::now() - t0).count();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
  const auto fresh = outputsIn(dir);
  // The previous run's outputs (seed 1): different bytes for every file. The shorter of the two
  // runs sets the range of the moments (the first may pay for a cold cache).
  const auto t1 = Clock::now();
  pid = start(dir, argvFor(1));
  ASSERT_TRUE(waitFor(pid, std::chrono::seconds(60), &status));
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const double seconds = std::min(first, std::chrono::duration<double>(Clock::now() - t1).count());
  const auto previous = outputsIn(dir);
  for (const auto& o : kOutputs) ASSERT_NE(previous.at(o), fresh.at(o)) << o;

  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> moment(0.0, seconds);
  const int trials = 20;
  int keptPrevious = 0, gotNew = 0, finished = 0;
  for (int t = 0; t < trials; ++t) {
    for (const auto& o : kOutputs) writeBytes(dir / o, previous.at(o));
    const int sig = t % 2 == 0 ? SIGINT : SIGTERM;
    const double delay = moment(rng);
    pid = start(dir, argvFor(2));
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    kill(pid, sig);
    ASSERT_TRUE(waitFor(pid, std::chrono::seconds(30), &status))
        << "trial " << t << ": the process did not end within 30 s of " << strsignal(sig);
    // Either the signal ended it, or it had finished (exit 0) before the signal came.
    EXPECT_TRUE((WIFSIGNALED(status) && WTERMSIG(status) == sig) || (WIFEXITED(status) && WEXITSTATUS(status) == 0))
        << "trial " << t << ": status " << status;

    if (WIFEXITED(status)) ++finished;
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    EXPECT_EQ(names.size(), kOutputs.size() + 1) << "trial " << t << " (" << strsignal(sig) << " after " << delay
                                                 << " s) left: " << ::testing::PrintToString(names);
    const auto now = outputsIn(dir);
    if (now == previous) ++keptPrevious;
    else if (now == fresh) ++gotNew;
    else {
      std::string which;
      for (const auto& o : kOutputs)
        which += o + (now.at(o) == previous.at(o) ? " previous, " : now.at(o) == fresh.at(o) ? " new, " : " neither, ");
      ADD_FAILURE() << "trial " << t << " (" << strsignal(sig) << " after " << delay << " s): a mixed set: " << which;
    }
  }
  std::printf("%d trials, run %.2f s: %d kept the previous set, %d have the new set (%d had finished before the signal)\n",
              trials, seconds, keptPrevious, gotNew, finished);
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
