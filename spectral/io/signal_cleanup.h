// Temporary files removed when the process is ended by SIGINT, SIGTERM or SIGHUP.
//
// installSignalCleanup() sets a handler for those three signals. The handler uses only
// async-signal-safe calls (unlink, signal, raise) and lock-free atomics: it removes every registered
// temporary and then ends the process by the same signal with its default action, so that the
// parent sees the usual "killed by SIGTERM" status. Registering a temporary is cheap and works
// without the handler installed (the registry is then simply never read).
//
// A publishing step (the renames of AtomicWriteSet::commit) runs between beginPublishing() and
// endPublishing(): a signal arriving in between is held until endPublishing(), so that a set of
// outputs is renamed whole or not at all. If the handler already began to clean up when
// beginPublishing() is called, beginPublishing() does not return (the process is ending).
#pragma once
#include <string>

namespace spectral {

void installSignalCleanup();

// Registers path (at most 4095 bytes) for removal by the handler; returns a slot number for
// unregisterTemporary, or -1 when every slot is taken (the file is then not cleaned on a signal).
int registerTemporary(const std::string& path);
void unregisterTemporary(int slot);

void beginPublishing();
// Delivers a signal held since beginPublishing(), if any (the process then ends).
void endPublishing();

}  // namespace spectral
