#pragma once
// PCD header parsing (internal to core/io; used by the PCD reader and `info`).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/scalar_type.hpp"

namespace wl {

struct PcdField {
  std::string name;
  int size = 4;     // bytes per element
  char type = 'F';  // F, I or U
  int count = 1;    // elements per point
  ScalarType scalar = ScalarType::F32;
  std::size_t offset = 0;  // byte offset inside one packed point record
};

struct PcdHeader {
  enum class Data { Ascii, Binary, BinaryCompressed };
  std::vector<PcdField> fields;
  std::uint64_t width = 0, height = 1, points = 0;
  Data data = Data::Ascii;
  std::size_t data_offset = 0;                   // first byte after the DATA line
  std::size_t point_size = 0;                    // bytes of one packed record
  int findField(const std::string& name) const;  // index or -1
};

// Parses the header of a PCD file held in memory. Throws InputError(file, ..., offset).
PcdHeader parsePcdHeader(const std::filesystem::path& file, const char* data, std::size_t size);

}  // namespace wl
