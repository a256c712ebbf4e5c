// AtomicWriteSet: outputs checked before they are made, published together, or not at all.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "io_test_util.h"
#include "spectral/io/atomic_write.h"

namespace fs = std::filesystem;
using spectral::AtomicWriteSet;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
void put(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }
auto writer(const std::string& text) {
  return [text](const std::string& tmp) { put(tmp, text); };
}
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(AtomicWriteSet, PublishesEveryFileAtCommitAndNotBefore) {
  const auto dir = spectral::test::scratchDir();
  put(dir / "a.txt", "old a");
  {
    AtomicWriteSet set;
    set.add((dir / "a.txt").string());
    set.add((dir / "b.txt").string());
    set.write((dir / "a.txt").string(), writer("new a"));
    set.write((dir / "b.txt").string(), writer("new b"));
    EXPECT_EQ(slurp(dir / "a.txt"), "old a");  // written, not yet published
    EXPECT_FALSE(fs::exists(dir / "b.txt"));
    set.commit();
  }
  EXPECT_EQ(slurp(dir / "a.txt"), "new a");
  EXPECT_EQ(slurp(dir / "b.txt"), "new b");
  EXPECT_EQ(spectral::test::countFiles(dir), 2);  // no temporary, no backup left
}

TEST(AtomicWriteSet, AFailedWriterLeavesEveryPreviousFile) {
  const auto dir = spectral::test::scratchDir();
  put(dir / "a.txt", "old a");
  put(dir / "b.txt", "old b");
  {
    AtomicWriteSet set;
    set.write((dir / "a.txt").string(), writer("new a"));
    const std::string e = errorOf([&] {
      set.write((dir / "b.txt").string(), [](const std::string& tmp) {
        put(tmp, "half");
        throw std::runtime_error("disk full");
      });
    });
    EXPECT_NE(e.find("cannot write '" + (dir / "b.txt").string() + "': disk full"), std::string::npos) << e;
  }  // destroyed without commit
  EXPECT_EQ(slurp(dir / "a.txt"), "old a");
  EXPECT_EQ(slurp(dir / "b.txt"), "old b");
  EXPECT_EQ(spectral::test::countFiles(dir), 2);
}

TEST(AtomicWriteSet, AFailedRenameUndoesTheRenamesBeforeIt) {
  const auto dir = spectral::test::scratchDir();
  put(dir / "a.txt", "old a");
  AtomicWriteSet set;
  set.write((dir / "a.txt").string(), writer("new a"));
  set.write((dir / "b.txt").string(), writer("new b"));
  set.write((dir / "c.txt").string(), writer("new c"));
  // b's target becomes a non-empty folder after the checks: its rename must fail.
  fs::create_directories(dir / "b.txt" / "inside");
  const std::string e = errorOf([&] { set.commit(); });
  EXPECT_NE(e.find("cannot write '" + (dir / "b.txt").string() + "': cannot rename"), std::string::npos) << e;
  EXPECT_EQ(slurp(dir / "a.txt"), "old a");  // restored from its hard link
  EXPECT_FALSE(fs::exists(dir / "c.txt"));
  EXPECT_EQ(spectral::test::countFiles(dir), 2);  // a.txt and the folder b.txt
}

TEST(AtomicWriteSet, ChecksEveryPathBeforeAnythingIsWritten) {
  const auto dir = spectral::test::scratchDir();
  fs::create_directories(dir / "folder.txt");
  put(dir / "file", "x");
  AtomicWriteSet set;
  set.add((dir / "ok.txt").string());
  EXPECT_NE(errorOf([&] { set.add((dir / "folder.txt").string()); }).find("it is a folder"), std::string::npos);
  EXPECT_NE(errorOf([&] { set.add((dir / "file" / "x.txt").string()); }).find("is not a folder"), std::string::npos);
  EXPECT_NE(errorOf([&] { set.add("/proc/x.txt"); }).find("cannot create a file in the folder '/proc'"), std::string::npos);
  EXPECT_NE(errorOf([&] { set.add((dir / "." / "ok.txt").string()); }).find("the same file"), std::string::npos);
  EXPECT_NE(errorOf([&] { set.add(""); }).find("empty output path"), std::string::npos);
  EXPECT_NE(errorOf([&] { set.add("/dev/null"); }).find("not a regular file"), std::string::npos);
  // A missing folder is fine when it can be made; it is made only when the file is written.
  set.add((dir / "new" / "deeper" / "x.txt").string());
  EXPECT_FALSE(fs::exists(dir / "new"));
  EXPECT_EQ(spectral::test::countFiles(dir), 2);  // the probes left nothing
}

TEST(AtomicWriteSet, FoldersMadeForAnAbandonedSetAreRemoved) {
  const auto dir = spectral::test::scratchDir();
  {
    AtomicWriteSet set;
    set.write((dir / "new" / "deeper" / "x.txt").string(), writer("x"));
    EXPECT_TRUE(fs::exists(dir / "new" / "deeper"));
  }
  EXPECT_FALSE(fs::exists(dir / "new"));
  {
    AtomicWriteSet set;
    set.write((dir / "kept" / "x.txt").string(), writer("x"));
    set.commit();
  }
  EXPECT_EQ(slurp(dir / "kept" / "x.txt"), "x");
}
