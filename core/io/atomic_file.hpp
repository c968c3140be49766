#pragma once
// Crash-safe saving: write to "<file>.tmp-XXXXXX" in the target's folder, then rename
// over the target on commit(). The destructor removes the temporary file when commit()
// was not reached (exception, cancellation), so no half-written output is left behind.
#include <filesystem>
#include <fstream>
#include <ostream>

namespace wl {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  std::ostream& stream();
  // Flushes, checks the stream, renames the temporary over the target. Throws wl::Error.
  void commit();
  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& tempPath() const { return temp_; }

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace wl
