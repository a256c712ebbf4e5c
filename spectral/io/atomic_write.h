// Writing files so that a failure leaves nothing half-written: each writer fills a temporary file
// in the target's folder, which is then renamed over the target.
//
// A set of outputs (AtomicWriteSet) is published together: every path is checked before the work
// that produces the files starts (add), every file is written to its temporary (write), and only
// when all are written are they renamed, one after the other with SIGINT/SIGTERM/SIGHUP held
// (commit). If a rename fails, the ones already done are undone (the previous file is kept as a
// hard link until the set is complete). On any failure the temporaries are removed and the previous
// files are left as they were. With installSignalCleanup() (signal_cleanup.h) a signal before the
// renames removes the temporaries too. What POSIX does not allow us to guarantee: SIGKILL or a
// crash during the renames (a few system calls) can leave part of the set renamed, and its
// temporaries and hard links behind.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace spectral {

class AtomicWriteSet {
 public:
  AtomicWriteSet() = default;
  AtomicWriteSet(const AtomicWriteSet&) = delete;
  AtomicWriteSet& operator=(const AtomicWriteSet&) = delete;
  ~AtomicWriteSet();  // removes the temporaries of a set not committed, and the folders it made

  // Checks now that path can be written, without creating anything: not empty, not a folder nor
  // any other non-regular file, not given twice, and its folder (or the nearest existing folder
  // above a missing one, which write() will create) is a folder in which a file can be created
  // (tried). Throws std::runtime_error "cannot write '<path>': <reason>".
  void add(const std::string& path);
  // Fills the temporary of path (added now if it was not) with write(tempPath). The temporary's
  // name keeps path's extension (image libraries choose the format by it). Throws as add().
  void write(const std::string& path, const std::function<void(const std::string& tempPath)>& write);
  // Renames every written temporary over its target (every added path must have been written).
  void commit();

 private:
  struct Entry {
    std::filesystem::path target, temp;
    int slot = -1;
    bool written = false;
  };
  Entry& entry(const std::string& path);
  void discard();
  std::vector<Entry> entries_;
  std::vector<std::filesystem::path> createdFolders_;
  bool done_ = false;
};

// Calls write(tempPath) and renames tempPath to path (a set of one). Creates missing parent
// folders. On any failure the temporary file is removed and std::runtime_error
// "cannot write '<path>': <reason>" is thrown. With a set, only writes into it (the set commits).
void writeAtomically(const std::string& path, const std::function<void(const std::string& tempPath)>& write);
void writeAtomically(const std::string& path, const std::function<void(const std::string& tempPath)>& write,
                     AtomicWriteSet* set);

}  // namespace spectral
