#pragma once
// Read-only memory map of a whole file (the fast path of our readers). An empty file
// maps to size() == 0 and data() == nullptr.
#include <cstddef>
#include <filesystem>

namespace wl {

class MappedFile {
 public:
  // Throws InputError (file, "cannot open ...") when the file cannot be read.
  explicit MappedFile(const std::filesystem::path& file);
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
};

}  // namespace wl
