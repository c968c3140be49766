#include "core/io/ply_header.hpp"

#include <charconv>
#include <optional>
#include <string_view>

#include "core/common/error.hpp"
#include "core/io/text_scan.hpp"

namespace wl {
namespace {

std::optional<ScalarType> plyType(std::string_view t) {
  if (t == "char" || t == "int8") return ScalarType::I8;
  if (t == "uchar" || t == "uint8") return ScalarType::U8;
  if (t == "short" || t == "int16") return ScalarType::I16;
  if (t == "ushort" || t == "uint16") return ScalarType::U16;
  if (t == "int" || t == "int32") return ScalarType::I32;
  if (t == "uint" || t == "uint32") return ScalarType::U32;
  if (t == "float" || t == "float32") return ScalarType::F32;
  if (t == "double" || t == "float64") return ScalarType::F64;
  return std::nullopt;
}

}  // namespace

int PlyElement::find(const std::string& property) const {
  for (std::size_t i = 0; i < properties.size(); ++i)
    if (properties[i].name == property) return static_cast<int>(i);
  return -1;
}

std::size_t PlyElement::fixedRecordSize() const {
  std::size_t s = 0;
  for (const auto& p : properties) {
    if (p.is_list) return 0;
    s += static_cast<std::size_t>(scalarSize(p.type));
  }
  return s;
}

std::uint64_t bytesBeforeElement(const std::filesystem::path& file, const PlyHeader& h,
                                 const PlyElement& element, std::uint64_t file_size) {
  const std::uint64_t body = file_size > h.data_offset ? file_size - h.data_offset : 0;
  std::uint64_t skip = 0;
  for (const PlyElement& e : h.elements) {
    if (&e == &element) break;
    if (e.properties.empty()) continue;  // empty records
    const std::uint64_t rec = e.fixedRecordSize();
    if (rec == 0)
      throw InputError(file,
                       "element " + e.name + " before " + element.name +
                           " has list properties (unsupported here)",
                       0);
    if (e.count > (body - skip) / rec)
      throw InputError(file,
                       "file is truncated: element " + e.name + " declares " +
                           std::to_string(e.count) + " records before the " + element.name +
                           " records",
                       file_size);
    skip += e.count * rec;
  }
  return skip;
}

const PlyElement* PlyHeader::find(const std::string& element) const {
  for (const auto& e : elements)
    if (e.name == element) return &e;
  return nullptr;
}

const char* plyFormatName(PlyHeader::Format f) {
  switch (f) {
    case PlyHeader::Format::Ascii:
      return "ascii";
    case PlyHeader::Format::BinaryLittleEndian:
      return "binary_little_endian";
    case PlyHeader::Format::BinaryBigEndian:
      return "binary_big_endian";
  }
  return "?";
}

PlyHeader parsePlyHeader(const std::filesystem::path& file, const char* data, std::size_t size) {
  if (size == 0) throw InputError(file, "empty file (no PLY header)", 0);
  if (size < 4 || std::string_view(data, 3) != "ply" || (data[3] != '\n' && data[3] != '\r'))
    throw InputError(file, "not a PLY file (magic \"ply\" missing on the first line)", 0);
  PlyHeader h;
  bool have_format = false;
  std::size_t pos = 0;
  auto fail = [&](std::size_t at, const std::string& what) {
    throw InputError(file, "PLY header: " + what, at);
  };
  for (int line_no = 0;; ++line_no) {
    if (pos >= size) fail(size, "no end_header line (truncated header)");
    const std::size_t line_at = pos;
    std::size_t eol = pos;
    while (eol < size && data[eol] != '\n') ++eol;
    if (eol - pos > 4096) fail(line_at, "header line longer than 4096 bytes (not a PLY header)");
    const std::string_view line(data + pos, eol - pos);
    pos = eol < size ? eol + 1 : size;
    if (line_no == 0) continue;  // "ply"
    const auto tok = splitTokens(line);
    if (tok.empty()) continue;
    const std::string_view key = tok[0];
    if (key == "comment" || key == "obj_info") continue;
    if (key == "end_header") {
      if (!have_format) fail(line_at, "no format line before end_header");
      h.data_offset = pos;
      return h;
    }
    if (key == "format") {
      if (tok.size() < 2) fail(line_at, "format line without a format");
      if (tok[1] == "ascii")
        h.format = PlyHeader::Format::Ascii;
      else if (tok[1] == "binary_little_endian")
        h.format = PlyHeader::Format::BinaryLittleEndian;
      else if (tok[1] == "binary_big_endian")
        h.format = PlyHeader::Format::BinaryBigEndian;
      else
        fail(line_at, "unknown format \"" + printable(tok[1]) + "\"");
      have_format = true;
    } else if (key == "element") {
      if (tok.size() != 3) fail(line_at, "element line needs a name and a count");
      PlyElement e;
      e.name = std::string(tok[1]);
      auto [p, ec] = std::from_chars(tok[2].data(), tok[2].data() + tok[2].size(), e.count);
      if (ec != std::errc() || p != tok[2].data() + tok[2].size())
        fail(line_at, "element " + e.name + " count \"" + printable(tok[2]) +
                          "\" is not a non-negative integer");
      h.elements.push_back(std::move(e));
    } else if (key == "property") {
      if (h.elements.empty()) fail(line_at, "property before any element");
      PlyProperty prop;
      if (tok.size() >= 2 && tok[1] == "list") {
        if (tok.size() != 5)
          fail(line_at, "list property needs: property list COUNT_TYPE ITEM_TYPE name");
        const auto ct = plyType(tok[2]), it = plyType(tok[3]);
        if (!ct || !it)
          fail(line_at, "unknown property type \"" + printable(!ct ? tok[2] : tok[3]) + "\"");
        if (*ct == ScalarType::F32 || *ct == ScalarType::F64)
          fail(line_at, "list count type must be an integer");
        prop.is_list = true;
        prop.count_type = *ct;
        prop.type = *it;
        prop.name = std::string(tok[4]);
      } else {
        if (tok.size() != 3) fail(line_at, "property line needs a type and a name");
        const auto t = plyType(tok[1]);
        if (!t) fail(line_at, "unknown property type \"" + printable(tok[1]) + "\"");
        prop.type = *t;
        prop.name = std::string(tok[2]);
      }
      h.elements.back().properties.push_back(std::move(prop));
    } else {
      fail(line_at, "unexpected \"" + printable(key) + "\"");
    }
  }
}

}  // namespace wl
