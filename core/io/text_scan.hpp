#pragma once
// Fast tokenizing of ASCII point data in a memory-mapped file (PCD ascii, PLY ascii).
#include <charconv>
#include <cstddef>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace wl {

// Header lines (PCD, PLY): tokens separated by spaces, tabs or carriage returns.
inline std::vector<std::string_view> splitTokens(std::string_view line) {
  std::vector<std::string_view> t;
  std::size_t i = 0;
  auto blank = [&](std::size_t k) { return line[k] == ' ' || line[k] == '\t' || line[k] == '\r'; };
  while (i < line.size()) {
    while (i < line.size() && blank(i)) ++i;
    const std::size_t b = i;
    while (i < line.size() && !blank(i)) ++i;
    if (i > b) t.push_back(line.substr(b, i - b));
  }
  return t;
}

// A token as it may be quoted in an error message: at most 24 printable characters.
inline std::string printable(std::string_view s) {
  std::string out;
  for (char ch : s.substr(0, 24)) out += (ch >= 32 && ch < 127) ? ch : '?';
  if (s.size() > 24) out += "...";
  return out;
}

struct TextCursor {
  const char* data;
  std::size_t size;
  std::size_t pos;

  bool atEnd() const { return pos >= size; }
  // Skips spaces, tabs and carriage returns, not newlines.
  void skipBlanks() {
    while (pos < size && (data[pos] == ' ' || data[pos] == '\t' || data[pos] == '\r')) ++pos;
  }
  // Skips blank lines and leading whitespace, including newlines.
  void skipWhitespace() {
    while (pos < size &&
           (data[pos] == ' ' || data[pos] == '\t' || data[pos] == '\r' || data[pos] == '\n'))
      ++pos;
  }
  bool atLineEnd() const { return pos >= size || data[pos] == '\n'; }
  void skipLine() {
    while (pos < size && data[pos] != '\n') ++pos;
    if (pos < size) ++pos;
  }
  // Parses one number on the current line (accepts nan, inf). False if none.
  bool number(float& v) {
    skipBlanks();
    if (atLineEnd()) return false;
    const char* first = data + pos;
    const char* last = data + size;
    if (*first == '+') ++first;  // from_chars rejects a leading '+'
    auto [p, ec] = std::from_chars(first, last, v);
    if (ec == std::errc::result_out_of_range) {  // denormal or huge: keep going like strtof
      double d = 0;
      auto r = std::from_chars(first, last, d);
      if (r.ec != std::errc() && r.ec != std::errc::result_out_of_range) return false;
      v = static_cast<float>(d);
      p = r.ptr;
    } else if (ec != std::errc()) {
      return false;
    }
    if (p < last && !(*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')) return false;
    pos = static_cast<std::size_t>(p - data);
    return true;
  }
  bool integer(long long& v) {
    skipBlanks();
    if (atLineEnd()) return false;
    const char* first = data + pos;
    const char* last = data + size;
    if (*first == '+') ++first;
    auto [p, ec] = std::from_chars(first, last, v);
    if (ec != std::errc()) return false;
    if (p < last && !(*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')) return false;
    pos = static_cast<std::size_t>(p - data);
    return true;
  }
  // Skips one token on the current line. False if none.
  bool skipToken() {
    skipBlanks();
    if (atLineEnd()) return false;
    while (pos < size &&
           !(data[pos] == ' ' || data[pos] == '\t' || data[pos] == '\r' || data[pos] == '\n'))
      ++pos;
    return true;
  }
};

}  // namespace wl
