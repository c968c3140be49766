#pragma once
// PLY header parsing (internal to core/io).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/scalar_type.hpp"

namespace wl {

struct PlyProperty {
  std::string name;
  ScalarType type = ScalarType::F32;  // value type (of the items, for a list)
  bool is_list = false;
  ScalarType count_type = ScalarType::U8;  // list length type
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  int find(const std::string& property) const;  // index or -1
  // Bytes of one binary record when no property is a list, else 0.
  std::size_t fixedRecordSize() const;
};

struct PlyHeader {
  enum class Format { Ascii, BinaryLittleEndian, BinaryBigEndian };
  Format format = Format::Ascii;
  std::vector<PlyElement> elements;
  std::size_t data_offset = 0;  // first byte after "end_header\n"
  const PlyElement* find(const std::string& element) const;
};

PlyHeader parsePlyHeader(const std::filesystem::path& file, const char* data, std::size_t size);
const char* plyFormatName(PlyHeader::Format f);  // "ascii", "binary_little_endian", ...

// Bytes of a binary body taken by the elements declared before `element` (one of h's), each
// a fixed-size record. Every count is checked against the bytes left before it is multiplied,
// since a wrapped product would point a reader anywhere in memory. Throws InputError naming
// the file for an element before it with list properties, or one whose records do not fit
// in file_size.
std::uint64_t bytesBeforeElement(const std::filesystem::path& file, const PlyHeader& h,
                                 const PlyElement& element, std::uint64_t file_size);

}  // namespace wl
