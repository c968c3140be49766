#pragma once
// Fast tokenizing of ASCII point data in a memory-mapped file (PCD ascii, PLY ascii).
#include <charconv>
#include <cstddef>
#include <system_error>

namespace wl {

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
    while (pos < size && (data[pos] == ' ' || data[pos] == '\t' || data[pos] == '\r' || data[pos] == '\n'))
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
    while (pos < size && !(data[pos] == ' ' || data[pos] == '\t' || data[pos] == '\r' || data[pos] == '\n'))
      ++pos;
    return true;
  }
};

}  // namespace wl
