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

namespace {

// Reads the header line by line (PCD v0.7: one keyword and its values per line, `#`
// comments), one method per keyword; every error names the file and the line's offset.
class HeaderReader {
 public:
  explicit HeaderReader(const std::filesystem::path& file) : file_(file) {}

  // Reads lines until DATA; returns the header with its field layout.
  PcdHeader read(const char* data, std::size_t size) {
    if (size == 0) throw InputError(file_, "empty file (no PCD header)", 0);
    std::size_t pos = 0;
    while (pos < size && !have_data_) {
      at_ = pos;
      std::size_t eol = pos;
      while (eol < size && data[eol] != '\n') ++eol;
      const std::string_view line(data + pos, eol - pos);
      pos = eol < size ? eol + 1 : size;
      tok_ = splitTokens(line);
      if (tok_.empty() || tok_[0][0] == '#') continue;
      keyword(pos);
    }
    if (!have_data_) fail(size, "PCD header: no DATA line (truncated header or not a PCD file)");
    checkComplete();
    layOutFields();
    return h_;
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    throw InputError(file_, what, at);
  }
  std::size_t args() const { return tok_.size() - 1; }

  std::uint64_t u64(std::string_view tok, const char* key) const {
    std::uint64_t v = 0;
    auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (ec != std::errc() || p != tok.data() + tok.size())
      fail(at_, std::string("PCD header: ") + key + " value \"" + printable(tok) +
                    "\" is not a non-negative integer");
    return v;
  }

  // SIZE, TYPE and COUNT give one entry per field of FIELDS.
  void needFields(const char* k) const {
    if (!have_fields_) fail(at_, std::string("PCD header: ") + k + " before FIELDS");
    if (args() != h_.fields.size())
      fail(at_, std::string("PCD header: ") + k + " has " + std::to_string(args()) +
                    " entries, FIELDS has " + std::to_string(h_.fields.size()));
  }

  void keyword(std::size_t next_line) {
    const std::string_view key = tok_[0];
    if (key == "VERSION" || key == "VIEWPOINT") return;  // informative only
    if (key == "FIELDS" || key == "COLUMNS") return fields();
    if (key == "SIZE") return sizes();
    if (key == "TYPE") return types();
    if (key == "COUNT") return counts();
    if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") return dimension(key);
    if (key == "DATA") return dataKind(next_line);
    fail(at_, "not a PCD file: unexpected \"" + printable(key) +
                  "\" in the header (expected VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, "
                  "VIEWPOINT, POINTS, DATA)");
  }

  void fields() {
    if (args() == 0) fail(at_, "PCD header: FIELDS lists no field");
    h_.fields.clear();
    for (std::size_t i = 1; i < tok_.size(); ++i)
      h_.fields.push_back(PcdField{std::string(tok_[i])});
    have_fields_ = true;
  }

  void sizes() {
    needFields("SIZE");
    for (std::size_t i = 0; i < args(); ++i) {
      const auto v = u64(tok_[i + 1], "SIZE");
      if (v != 1 && v != 2 && v != 4 && v != 8)
        fail(at_, "PCD header: SIZE " + std::to_string(v) + " of field " + h_.fields[i].name +
                      " is not 1, 2, 4 or 8");
      h_.fields[i].size = static_cast<int>(v);
    }
    have_size_ = true;
  }

  void types() {
    needFields("TYPE");
    for (std::size_t i = 0; i < args(); ++i) {
      const std::string_view t = tok_[i + 1];
      if (t.size() != 1 || (t[0] != 'F' && t[0] != 'I' && t[0] != 'U'))
        fail(at_, "PCD header: unknown TYPE \"" + printable(t) + "\" of field " +
                      h_.fields[i].name + " (expected F, I or U)");
      h_.fields[i].type = t[0];
    }
    have_type_ = true;
  }

  // COUNT defaults to 1 per field.
  void counts() {
    needFields("COUNT");
    for (std::size_t i = 0; i < args(); ++i) {
      const auto v = u64(tok_[i + 1], "COUNT");
      if (v == 0 || v > 1000000)
        fail(at_, "PCD header: COUNT of field " + h_.fields[i].name + " is out of range");
      h_.fields[i].count = static_cast<int>(v);
    }
  }

  void dimension(std::string_view key) {
    if (args() != 1) fail(at_, "PCD header: " + std::string(key) + " needs one value");
    const auto v = u64(tok_[1], std::string(key).c_str());
    if (key == "WIDTH")
      h_.width = v, have_width_ = true;
    else if (key == "HEIGHT")
      h_.height = v;
    else
      h_.points = v, have_points_ = true;
  }

  // The last header line: the data start right after it.
  void dataKind(std::size_t next_line) {
    if (args() != 1) fail(at_, "PCD header: DATA needs one value");
    if (tok_[1] == "ascii")
      h_.data = PcdHeader::Data::Ascii;
    else if (tok_[1] == "binary")
      h_.data = PcdHeader::Data::Binary;
    else if (tok_[1] == "binary_compressed")
      h_.data = PcdHeader::Data::BinaryCompressed;
    else
      fail(at_, "PCD header: unknown DATA \"" + printable(tok_[1]) +
                    "\" (ascii, binary, binary_compressed)");
    have_data_ = true;
    h_.data_offset = next_line;
  }

  // The keywords every header needs, and sizes that agree: POINTS defaults to
  // WIDTH x HEIGHT, which is refused above 2^40 points before anything is allocated.
  void checkComplete() {
    const std::size_t at = h_.data_offset;
    if (!have_fields_ || !have_size_ || !have_type_)
      fail(at, "PCD header: FIELDS, SIZE and TYPE are required");
    if (!have_width_) fail(at, "PCD header: WIDTH is missing");
    if (h_.height != 0 && h_.width > (std::uint64_t{1} << 40) / h_.height)
      fail(at, "PCD header: WIDTH x HEIGHT is implausibly large");
    if (!have_points_) h_.points = h_.width * h_.height;
    if (h_.width * h_.height != h_.points)
      fail(at, "PCD header: WIDTH x HEIGHT = " + std::to_string(h_.width * h_.height) +
                   " but POINTS = " + std::to_string(h_.points));
  }

  // Each field's scalar type and byte offset within a point; the point's size.
  void layOutFields() {
    std::size_t offset = 0;
    for (auto& f : h_.fields) {
      const auto st = scalarFor(f.type, f.size);
      if (!st)
        fail(h_.data_offset, "PCD header: field " + f.name + " has TYPE " + f.type + " with SIZE " +
                                 std::to_string(f.size) + ", which PCD does not define");
      f.scalar = *st;
      f.offset = offset;
      offset += static_cast<std::size_t>(f.size) * static_cast<std::size_t>(f.count);
    }
    h_.point_size = offset;
  }

  const std::filesystem::path& file_;
  PcdHeader h_;
  std::vector<std::string_view> tok_;
  std::size_t at_ = 0;  // offset of the line being read
  bool have_fields_ = false, have_size_ = false, have_type_ = false, have_width_ = false,
       have_points_ = false, have_data_ = false;
};

}  // namespace

PcdHeader parsePcdHeader(const std::filesystem::path& file, const char* data, std::size_t size) {
  return HeaderReader(file).read(data, size);
}

}  // namespace wl
