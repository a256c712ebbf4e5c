#include "signal_cleanup.h"

#include <pthread.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>

namespace spectral {

namespace {

// Lock-free atomics are the only shared state the handler touches ([support.signal] of C++17:
// their operations are signal-safe).
static_assert(std::atomic<int>::is_always_lock_free);

constexpr int kSlots = 64;
constexpr size_t kPathMax = 4096;

// A slot goes Free → Filling (the path is being copied) → Active → Free (unregistered), or
// Active → Claimed by the handler, which then owns it until the process ends.
enum SlotState : int { kFree = 0, kFilling = 1, kActive = 2, kClaimed = 3 };
struct Slot {
  std::atomic<int> state{kFree};
  char path[kPathMax];
};
Slot gSlots[kSlots];

// Idle → Dying (a handler is cleaning up; the process ends) or Idle → Publishing → Idle.
enum Phase : int { kIdle = 0, kPublishing = 1, kDying = 2 };
std::atomic<int> gPhase{kIdle};
std::atomic<int> gHeldSignal{0};

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

[[noreturn]] void waitForTheEnd() {
  // Another thread's handler is removing the temporaries and will end the process.
  for (;;) ::pause();
}

void onSignal(int sig) {
  int expected = kIdle;
  if (!gPhase.compare_exchange_strong(expected, kDying)) {
    if (expected == kPublishing) gHeldSignal.store(sig);
    return;  // publishing: held until endPublishing(); dying: the other handler ends the process
  }
  for (Slot& s : gSlots) {
    int active = kActive;
    if (s.state.compare_exchange_strong(active, kClaimed)) ::unlink(s.path);
  }
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  sigaction(sig, &dfl, nullptr);
  raise(sig);  // pending until this handler returns (sig is blocked while it runs), then fatal
}

sigset_t handledSet() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : kSignals) sigaddset(&set, s);
  return set;
}

thread_local sigset_t tPreviousMask;

}  // namespace

void installSignalCleanup() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sa.sa_mask = handledSet();  // one handler at a time per thread
  sa.sa_flags = 0;
  for (int s : kSignals) sigaction(s, &sa, nullptr);
}

int registerTemporary(const std::string& path) {
  if (path.size() >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!gSlots[i].state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(gSlots[i].path, path.c_str(), path.size() + 1);
    gSlots[i].state.store(kActive);
    // A handler that began before the store above may not have seen this slot: the caller must
    // then not create the file. The process is ending anyway.
    if (gPhase.load() == kDying) waitForTheEnd();
    return i;
  }
  return -1;
}

void unregisterTemporary(int slot) {
  if (slot < 0 || slot >= kSlots) return;
  int active = kActive;
  gSlots[slot].state.compare_exchange_strong(active, kFree);  // a claimed slot stays the handler's
}

void beginPublishing() {
  const sigset_t set = handledSet();
  pthread_sigmask(SIG_BLOCK, &set, &tPreviousMask);
  int expected = kIdle;
  while (!gPhase.compare_exchange_strong(expected, kPublishing)) {
    if (expected == kDying) waitForTheEnd();
    expected = kIdle;
  }
}

void endPublishing() {
  gPhase.store(kIdle);
  const int held = gHeldSignal.exchange(0);
  pthread_sigmask(SIG_SETMASK, &tPreviousMask, nullptr);  // a signal sent to this thread arrives here
  if (held != 0) raise(held);
}

}  // namespace spectral
