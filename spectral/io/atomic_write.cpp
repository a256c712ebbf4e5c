#include "atomic_write.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "signal_cleanup.h"

namespace fs = std::filesystem;

namespace spectral {

namespace {

std::atomic<unsigned> gCounter{0};

// ".<stem>.<kind>-<pid>-<n><ext>" beside the target.
fs::path hiddenSibling(const fs::path& target, const char* kind) {
  return target.parent_path() / fmt::format(".{}.{}-{}-{}{}", target.stem().string(), kind, static_cast<long>(::getpid()),
                                            gCounter.fetch_add(1), target.extension().string());
}

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw std::runtime_error(fmt::format("cannot write '{}': {}", path, reason));
}

std::string folderName(const fs::path& p) { return p.empty() ? std::string(".") : p.string(); }

// Creates and removes a file in dir: the only sure test that files can be created there
// (permission bits say nothing to root, nor about read-only mounts or /proc).
void probeFolder(const fs::path& dir, const std::string& path) {
  for (int attempt = 0; attempt < 8; ++attempt) {
    const fs::path probe = (dir.empty() ? fs::path(".") : dir) /
                           fmt::format(".spectral-probe-{}-{}", static_cast<long>(::getpid()), gCounter.fetch_add(1));
    const int slot = registerTemporary(probe.string());
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    const int err = errno;
    if (fd >= 0) {
      ::close(fd);
      ::unlink(probe.c_str());
    }
    unregisterTemporary(slot);
    if (fd >= 0) return;
    if (err != EEXIST) fail(path, fmt::format("cannot create a file in the folder '{}': {}", folderName(dir), std::strerror(err)));
  }
  fail(path, fmt::format("cannot create a file in the folder '{}'", folderName(dir)));
}

// The nearest folder of target that exists (target's own folder, or one above a missing chain).
fs::path nearestExistingFolder(const fs::path& target, const std::string& path) {
  fs::path dir = target.parent_path();
  for (;;) {
    std::error_code ec;
    const fs::file_status st = fs::status(dir.empty() ? fs::path(".") : dir, ec);
    if (fs::exists(st)) {
      if (!fs::is_directory(st)) fail(path, fmt::format("'{}' is not a folder", folderName(dir)));
      return dir;
    }
    if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
      fail(path, fmt::format("cannot inspect '{}': {}", folderName(dir), ec.message()));
    if (dir.empty() || dir == dir.root_path()) fail(path, fmt::format("the folder '{}' cannot be reached", folderName(dir)));
    if (ec == std::errc::not_a_directory) {
      // Some component above is a file: find it for the message.
      dir = dir.parent_path();
      continue;
    }
    dir = dir.parent_path();
  }
}

void syncFile(const fs::path& p, const std::string& path) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(path, fmt::format("the writer left no file ({})", std::strerror(errno)));
  const bool ok = ::fsync(fd) == 0 || errno == EINVAL || errno == EROFS;  // EINVAL: no sync on this file system
  const int err = errno;
  ::close(fd);
  if (!ok) fail(path, fmt::format("cannot flush the file to disk: {}", std::strerror(err)));
}

void syncFolder(const fs::path& dir) {
  const int fd = ::open(folderName(dir).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);  // durability only: the renames are done whatever this says
  ::close(fd);
}

fs::path identity(const fs::path& target) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(target, ec), ec);
  return ec ? target : p;
}

}  // namespace

AtomicWriteSet::~AtomicWriteSet() {
  if (!done_) discard();
}

void AtomicWriteSet::discard() {
  for (Entry& e : entries_) {
    if (e.written || e.slot >= 0) ::unlink(e.temp.c_str());
    unregisterTemporary(e.slot);
    e.slot = -1;
    e.written = false;
  }
  for (auto it = createdFolders_.rbegin(); it != createdFolders_.rend(); ++it) {
    std::error_code ignored;
    fs::remove(*it, ignored);  // only if still empty
  }
  createdFolders_.clear();
  done_ = true;
}

void AtomicWriteSet::add(const std::string& path) {
  if (done_) throw std::logic_error("AtomicWriteSet::add after commit");
  if (path.empty()) fail(path, "empty output path");
  const fs::path target(path);
  if (!target.has_filename()) fail(path, "not a file name");
  std::error_code ec;
  const fs::file_status st = fs::status(target, ec);
  if (fs::is_directory(st)) fail(path, "it is a folder; expected a file name");
  if (fs::exists(st) && !fs::is_regular_file(st)) fail(path, "it exists and is not a regular file");
  const fs::path id = identity(target);
  for (const Entry& e : entries_)
    if (identity(e.target) == id) fail(path, fmt::format("the same file as the output '{}'", e.target.string()));
  probeFolder(nearestExistingFolder(target, path), path);
  Entry e;
  e.target = target;
  e.temp = hiddenSibling(target, "tmp");
  entries_.push_back(std::move(e));
}

AtomicWriteSet::Entry& AtomicWriteSet::entry(const std::string& path) {
  for (Entry& e : entries_)
    if (e.target == fs::path(path)) return e;
  add(path);
  return entries_.back();
}

void AtomicWriteSet::write(const std::string& path, const std::function<void(const std::string& tempPath)>& write) {
  Entry& e = entry(path);
  if (e.written) fail(path, "written twice");
  // Missing folders, from the top down; removed again if the set is discarded.
  const fs::path dir = e.target.parent_path();
  std::error_code ec;
  if (!dir.empty() && !fs::exists(dir, ec)) {
    std::vector<fs::path> missing;
    for (fs::path d = dir; !d.empty() && !fs::exists(d, ec); d = d.parent_path()) {
      missing.push_back(d);
      if (d == d.root_path()) break;
    }
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
      if (!fs::create_directory(*it, ec) && ec)
        fail(path, fmt::format("cannot create folder '{}': {}", it->string(), ec.message()));
      createdFolders_.push_back(*it);
    }
  }
  e.slot = registerTemporary(e.temp.string());
  try {
    write(e.temp.string());
    syncFile(e.temp, path);
  } catch (const std::exception& ex) {
    ::unlink(e.temp.c_str());
    unregisterTemporary(e.slot);
    e.slot = -1;
    const std::string what = ex.what();
    if (what.rfind("cannot write '" + path + "'", 0) == 0) throw;
    fail(path, what);
  }
  e.written = true;
}

void AtomicWriteSet::commit() {
  if (done_) throw std::logic_error("AtomicWriteSet::commit twice");
  for (const Entry& e : entries_)
    if (!e.written) {
      const std::string t = e.target.string();
      discard();
      fail(t, "not written (the set was committed without it)");
    }
  const size_t n = entries_.size();
  std::vector<fs::path> backups(n);
  std::string failure;
  size_t failed = n, done = 0;
  beginPublishing();
  for (size_t i = 0; i < n; ++i) {
    const Entry& e = entries_[i];
    std::error_code ec;
    if (fs::is_regular_file(e.target, ec)) {
      const fs::path b = hiddenSibling(e.target, "old");
      if (::link(e.target.c_str(), b.c_str()) == 0) backups[i] = b;  // else: no way back for this one
    }
    if (::rename(e.temp.c_str(), e.target.c_str()) != 0) {
      failure = std::strerror(errno);
      failed = i;
      break;
    }
    ++done;
  }
  if (!failure.empty()) {
    for (size_t j = done; j-- > 0;) {  // undo, newest first
      const Entry& e = entries_[j];
      if (!backups[j].empty()) ::rename(backups[j].c_str(), e.target.c_str());
      else ::unlink(e.target.c_str());
      backups[j].clear();
    }
    for (size_t j = done; j < n; ++j) ::unlink(entries_[j].temp.c_str());
  }
  for (const fs::path& b : backups)
    if (!b.empty()) ::unlink(b.c_str());
  for (Entry& e : entries_) {
    unregisterTemporary(e.slot);
    e.slot = -1;
    e.written = false;
  }
  if (failure.empty()) createdFolders_.clear();
  done_ = true;
  endPublishing();
  if (!failure.empty()) {
    for (auto it = createdFolders_.rbegin(); it != createdFolders_.rend(); ++it) {
      std::error_code ignored;
      fs::remove(*it, ignored);
    }
    fail(entries_[failed].target.string(), fmt::format("cannot rename the temporary file: {}", failure));
  }
  std::vector<fs::path> folders;
  for (const Entry& e : entries_)
    if (std::find(folders.begin(), folders.end(), e.target.parent_path()) == folders.end())
      folders.push_back(e.target.parent_path());
  for (const fs::path& d : folders) syncFolder(d);
}

void writeAtomically(const std::string& path, const std::function<void(const std::string& tempPath)>& write) {
  AtomicWriteSet set;
  set.write(path, write);
  set.commit();
}

void writeAtomically(const std::string& path, const std::function<void(const std::string& tempPath)>& write,
                     AtomicWriteSet* set) {
  if (set) set->write(path, write);
  else writeAtomically(path, write);
}

}  // namespace spectral
