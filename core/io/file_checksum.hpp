#pragma once
// A fast 64-bit checksum of a file's bytes (not cryptographic): what the stage cache
// records for each file of a result folder, so that a damaged entry (truncated, edited
// in place through a published hard link, bit rot) is found before it is served.
#include <cstddef>
#include <cstdint>
#include <filesystem>

namespace wl {

std::uint64_t bytesChecksum(const char* data, std::size_t size);
// Throws InputError when the file cannot be read.
std::uint64_t fileChecksum(const std::filesystem::path& file);

}  // namespace wl
