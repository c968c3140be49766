#include "core/common/error.hpp"

namespace wl {
namespace {
std::string format(const std::filesystem::path& file, const std::string& reason,
                   const std::optional<std::uint64_t>& offset,
                   const std::optional<std::uint64_t>& record) {
  std::string s = file.string();
  if (offset) s += ": at byte " + std::to_string(*offset);
  if (record) s += (offset ? ", record " : ": record ") + std::to_string(*record);
  s += ": " + reason;
  return s;
}
}  // namespace

InputError::InputError(std::filesystem::path file, std::string what_is_wrong,
                       std::optional<std::uint64_t> byte_offset,
                       std::optional<std::uint64_t> record)
    : Error(format(file, what_is_wrong, byte_offset, record)),
      file_(std::move(file)),
      reason_(std::move(what_is_wrong)),
      offset_(byte_offset),
      record_(record) {}

bool pathMissing(const std::error_code& ec) {
  return !ec || ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory;
}

}  // namespace wl
