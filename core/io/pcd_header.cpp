#include "core/io/pcd_header.hpp"

#include <charconv>
#include <optional>
#include <string_view>

#include "core/common/error.hpp"
#include "core/io/text_scan.hpp"

namespace wl {
namespace {

std::optional<ScalarType> scalarFor(char type, int size) {
  if (type == 'F') {
    if (size == 4) return ScalarType::F32;
    if (size == 8) return ScalarType::F64;
  } else if (type == 'I' || type == 'U') {
    const bool u = type == 'U';
    switch (size) {
      case 1:
        return u ? ScalarType::U8 : ScalarType::I8;
      case 2:
        return u ? ScalarType::U16 : ScalarType::I16;
      case 4:
        return u ? ScalarType::U32 : ScalarType::I32;
      case 8:
        return u ? ScalarType::U64 : ScalarType::I64;
      default:
        break;
    }
  }
  return std::nullopt;
}

}  // namespace

int PcdHeader::findField(const std::string& name) const {
  for (std::size_t i = 0; i < fields.size(); ++i)
    if (fields[i].name == name) return static_cast<int>(i);
  return -1;
}

PcdHeader parsePcdHeader(const std::filesystem::path& file, const char* data, std::size_t size) {
  if (size == 0) throw InputError(file, "empty file (no PCD header)", 0);
  PcdHeader h;
  bool have_fields = false, have_size = false, have_type = false, have_count = false,
       have_width = false, have_points = false, have_data = false;
  std::size_t pos = 0;
  auto fail = [&](std::size_t at, const std::string& what) -> void {
    throw InputError(file, what, at);
  };
  auto parseU64 = [&](std::string_view tok, std::size_t at, const char* key) {
    std::uint64_t v = 0;
    auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (ec != std::errc() || p != tok.data() + tok.size())
      fail(at, std::string("PCD header: ") + key + " value \"" + printable(tok) +
                   "\" is not a non-negative integer");
    return v;
  };
  while (pos < size && !have_data) {
    const std::size_t line_at = pos;
    std::size_t eol = pos;
    while (eol < size && data[eol] != '\n') ++eol;
    const std::string_view line(data + pos, eol - pos);
    pos = eol < size ? eol + 1 : size;
    const auto tok = splitTokens(line);
    if (tok.empty() || tok[0][0] == '#') continue;
    const std::string_view key = tok[0];
    const std::size_t n_args = tok.size() - 1;
    auto needFields = [&](const char* k) {
      if (!have_fields) fail(line_at, std::string("PCD header: ") + k + " before FIELDS");
      if (n_args != h.fields.size())
        fail(line_at, std::string("PCD header: ") + k + " has " + std::to_string(n_args) +
                          " entries, FIELDS has " + std::to_string(h.fields.size()));
    };
    if (key == "VERSION" || key == "VIEWPOINT") {
      // informative only
    } else if (key == "FIELDS" || key == "COLUMNS") {
      if (n_args == 0) fail(line_at, "PCD header: FIELDS lists no field");
      h.fields.clear();
      for (std::size_t i = 1; i < tok.size(); ++i)
        h.fields.push_back(PcdField{std::string(tok[i])});
      have_fields = true;
    } else if (key == "SIZE") {
      needFields("SIZE");
      for (std::size_t i = 0; i < n_args; ++i) {
        const auto v = parseU64(tok[i + 1], line_at, "SIZE");
        if (v != 1 && v != 2 && v != 4 && v != 8)
          fail(line_at, "PCD header: SIZE " + std::to_string(v) + " of field " + h.fields[i].name +
                            " is not 1, 2, 4 or 8");
        h.fields[i].size = static_cast<int>(v);
      }
      have_size = true;
    } else if (key == "TYPE") {
      needFields("TYPE");
      for (std::size_t i = 0; i < n_args; ++i) {
        if (tok[i + 1].size() != 1 ||
            (tok[i + 1][0] != 'F' && tok[i + 1][0] != 'I' && tok[i + 1][0] != 'U'))
          fail(line_at, "PCD header: unknown TYPE \"" + printable(tok[i + 1]) + "\" of field " +
                            h.fields[i].name + " (expected F, I or U)");
        h.fields[i].type = tok[i + 1][0];
      }
      have_type = true;
    } else if (key == "COUNT") {
      needFields("COUNT");
      for (std::size_t i = 0; i < n_args; ++i) {
        const auto v = parseU64(tok[i + 1], line_at, "COUNT");
        if (v == 0 || v > 1000000)
          fail(line_at, "PCD header: COUNT of field " + h.fields[i].name + " is out of range");
        h.fields[i].count = static_cast<int>(v);
      }
      have_count = true;
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      if (n_args != 1) fail(line_at, "PCD header: " + std::string(key) + " needs one value");
      const auto v = parseU64(tok[1], line_at, std::string(key).c_str());
      if (key == "WIDTH")
        h.width = v, have_width = true;
      else if (key == "HEIGHT")
        h.height = v;
      else
        h.points = v, have_points = true;
    } else if (key == "DATA") {
      if (n_args != 1) fail(line_at, "PCD header: DATA needs one value");
      if (tok[1] == "ascii")
        h.data = PcdHeader::Data::Ascii;
      else if (tok[1] == "binary")
        h.data = PcdHeader::Data::Binary;
      else if (tok[1] == "binary_compressed")
        h.data = PcdHeader::Data::BinaryCompressed;
      else
        fail(line_at, "PCD header: unknown DATA \"" + printable(tok[1]) +
                          "\" (ascii, binary, binary_compressed)");
      have_data = true;
      h.data_offset = pos;
    } else {
      fail(line_at,
           "not a PCD file: unexpected \"" + printable(key) +
               "\" in the header (expected VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, "
               "VIEWPOINT, POINTS, DATA)");
    }
  }
  if (!have_data) fail(size, "PCD header: no DATA line (truncated header or not a PCD file)");
  if (!have_fields || !have_size || !have_type)
    fail(h.data_offset, "PCD header: FIELDS, SIZE and TYPE are required");
  if (!have_width) fail(h.data_offset, "PCD header: WIDTH is missing");
  (void)have_count;  // COUNT defaults to 1 per field
  if (h.height != 0 && h.width > (std::uint64_t{1} << 40) / h.height)
    fail(h.data_offset, "PCD header: WIDTH x HEIGHT is implausibly large");
  if (!have_points) h.points = h.width * h.height;
  if (h.width * h.height != h.points)
    fail(h.data_offset, "PCD header: WIDTH x HEIGHT = " + std::to_string(h.width * h.height) +
                            " but POINTS = " + std::to_string(h.points));
  std::size_t offset = 0;
  for (auto& f : h.fields) {
    const auto st = scalarFor(f.type, f.size);
    if (!st)
      fail(h.data_offset, "PCD header: field " + f.name + " has TYPE " + f.type + " with SIZE " +
                              std::to_string(f.size) + ", which PCD does not define");
    f.scalar = *st;
    f.offset = offset;
    offset += static_cast<std::size_t>(f.size) * static_cast<std::size_t>(f.count);
  }
  h.point_size = offset;
  return h;
}

}  // namespace wl
