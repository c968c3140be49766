#pragma once
// Read-only memory map of a whole file (the fast path of our readers), or a view of bytes
// already in memory, which every reader taking a MappedFile reads exactly like a file (the
// in-memory entry point of the fuzzers and tests). Empty: size() == 0, data() == nullptr.
#include <cstddef>
#include <filesystem>

namespace wl {

class MappedFile {
 public:
  // Throws InputError (file, "cannot open ...") when the file cannot be read.
  explicit MappedFile(const std::filesystem::path& file);
  // A view of [data, data + size), which the caller keeps alive and unchanged while this
  // object lives; `name` is the file the readers' errors name.
  MappedFile(std::filesystem::path name, const char* data, std::size_t size);
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile();

  const char* data() const { return data_; }
  std::size_t size() const { return size_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  bool mapped_ = false;  // data_ is our mapping (unmapped on destruction), not a view
};

}  // namespace wl
