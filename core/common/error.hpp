#pragma once
// The one root of Waterline's exceptions (docs/architecture.md habit 5). Algorithms return result
// structs; exceptions are for misuse and for I/O at the boundary.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

namespace wl {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input data: names the file, where in it (byte offset or record), and what is wrong.
// waterline-cli maps it to exit code 3.
class InputError : public Error {
 public:
  InputError(std::filesystem::path file, std::string what_is_wrong,
             std::optional<std::uint64_t> byte_offset = std::nullopt,
             std::optional<std::uint64_t> record = std::nullopt);
  const std::filesystem::path& file() const { return file_; }
  const std::optional<std::uint64_t>& byteOffset() const { return offset_; }
  const std::optional<std::uint64_t>& record() const { return record_; }
  const std::string& reason() const { return reason_; }

 private:
  std::filesystem::path file_;
  std::string reason_;
  std::optional<std::uint64_t> offset_;
  std::optional<std::uint64_t> record_;
};

// Impossible parameters or API misuse (exit code 2 at the CLI).
class UsageError : public Error {
 public:
  using Error::Error;
};

// A long job stopped because the user asked it to (exit code 4 at the CLI).
class CancelledError : public Error {
 public:
  CancelledError() : Error("cancelled") {}
};

// True when a filesystem query (is_directory, exists, ...) that failed with ec failed
// because the path is absent (or one of its components is not a folder); false when the
// system gave another reason, e.g. "Permission denied" for a folder this process may not
// search, which a message must then name rather than call the path missing.
bool pathMissing(const std::error_code& ec);

}  // namespace wl
