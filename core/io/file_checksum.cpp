#include "core/io/file_checksum.hpp"

#include <cstring>

#include "core/io/mapped_file.hpp"

namespace wl {
namespace {

std::uint64_t mix(std::uint64_t h, std::uint64_t word) {
  h = (h ^ word) * 0xff51afd7ed558ccdull;
  return h ^ (h >> 32);
}

}  // namespace

std::uint64_t bytesChecksum(const char* data, std::size_t size) {
  std::uint64_t h = 0x9e3779b97f4a7c15ull ^ size;
  std::size_t i = 0;
  for (; i + 8 <= size; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, data + i, 8);
    h = mix(h, w);
  }
  if (i < size) {
    std::uint64_t w = 0;
    std::memcpy(&w, data + i, size - i);
    h = mix(h, w ^ (std::uint64_t{size - i} << 56));
  }
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  return h ^ (h >> 33);
}

std::uint64_t fileChecksum(const std::filesystem::path& file) {
  const MappedFile bytes(file);
  return bytesChecksum(bytes.data(), bytes.size());
}

}  // namespace wl
