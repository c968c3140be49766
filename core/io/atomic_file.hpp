#pragma once
// Crash-safe saving: write to "<file>.tmp-<pid>-XXXXXX" in the target's folder, then
// flush and rename over the target on commit() (with Sync::Yes, fsync first: the user's
// own work, the project file, also survives a power cut; results can be recomputed, and
// an fsync per scan file would cost a simulated mission seconds). The destructor removes the
// temporary file when commit() was not reached (exception, cancellation), so no
// half-written output is left behind; a temporary left by a process that was killed is
// removed by the next save of the same file (removeStaleTemps). Every failure (folder
// not writable, disk full, file size limit, I/O error) throws wl::Error naming the
// target and the system's reason, and leaves the previous file untouched.
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>

#include "core/common/error.hpp"

namespace wl {

// ".tmp-<pid>-<6 random characters>": the name part of every temporary file or folder
// that is renamed into place when complete (saves, stage folders, published outputs).
std::string tempSuffix();

// Removes the entries of `dir` named "<prefix>.tmp-<pid>-..." whose process <pid> no
// longer runs: what a killed save or stage left. An empty prefix matches every name.
// Only the folder's first 512 entries are looked at, so that saving each of the 18,000
// scans of a long simulated mission into one folder stays linear (an output folder or a
// project's folder holds far fewer). Returns how many were removed; errors are ignored
// (best effort).
int removeStaleTemps(const std::filesystem::path& dir, const std::string& prefix);

// The error of a failed save of `target`: "<target>: <what> failed: <the system's reason>
// (disk full | over the file size limit); the previous file, if any, is unchanged".
Error writeFailure(const std::filesystem::path& target, const std::string& what, int err);

class AtomicFile {
 public:
  enum class Sync { No, Yes };
  explicit AtomicFile(std::filesystem::path target, Sync sync = Sync::No);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  std::ostream& stream();
  // Throws the wl::Error commit() would for a write that failed so far (full disk, size
  // limit, I/O error), for a writer whose library reports only "false" on a bad stream.
  void throwIfWriteFailed();
  // Flushes (and fsyncs), renames the temporary over the target. Throws wl::Error.
  void commit();
  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& tempPath() const { return temp_; }

 private:
  class Buffer;
  [[noreturn]] void fail(const std::string& what, int err);

  std::filesystem::path target_;
  std::filesystem::path temp_;
  Sync sync_;
  int fd_ = -1;
  std::unique_ptr<Buffer> buf_;
  std::unique_ptr<std::ostream> out_;
  bool committed_ = false;
};

}  // namespace wl
