#pragma once
// A LAS 1.4 reader written from the specification's tables alone (ASPRS LAS 1.4 R15,
// Table 3: public header block; Table 13: point data record format 6), sharing no code
// with core/io/las: the independent reader of the LAS tests.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace wl::test {

struct LasFile {
  std::vector<char> bytes;
  template <class T>
  T at(std::size_t off) const {
    T v;
    std::memcpy(&v, bytes.data() + off, sizeof(T));
    return v;
  }
  std::string text(std::size_t off, std::size_t n) const {
    std::string s(bytes.data() + off, n);
    return s.substr(0, s.find('\0'));
  }
};

LasFile load(const std::filesystem::path& f) {
  LasFile l;
  l.bytes.resize(std::filesystem::file_size(f));
  std::ifstream(f, std::ios::binary).read(l.bytes.data(), std::streamsize(l.bytes.size()));
  return l;
}

struct LasPoint {
  double x, y, z;
  std::uint16_t intensity;
  std::uint8_t returns, flags, classification, user_data;
  double gps_time;
};

// Every record of format 6, coordinates scaled and offset.
std::vector<LasPoint> points(const LasFile& l) {
  const auto offset = l.at<std::uint32_t>(96);
  const auto length = l.at<std::uint16_t>(105);
  const auto n = l.at<std::uint64_t>(247);
  double scale[3], off[3];
  for (int a = 0; a < 3; ++a) {
    scale[a] = l.at<double>(131 + 8 * a);
    off[a] = l.at<double>(155 + 8 * a);
  }
  std::vector<LasPoint> out;
  for (std::uint64_t i = 0; i < n; ++i) {
    const std::size_t r = offset + i * length;
    LasPoint p;
    p.x = l.at<std::int32_t>(r) * scale[0] + off[0];
    p.y = l.at<std::int32_t>(r + 4) * scale[1] + off[1];
    p.z = l.at<std::int32_t>(r + 8) * scale[2] + off[2];
    p.intensity = l.at<std::uint16_t>(r + 12);
    p.returns = l.at<std::uint8_t>(r + 14);
    p.flags = l.at<std::uint8_t>(r + 15);
    p.classification = l.at<std::uint8_t>(r + 16);
    p.user_data = l.at<std::uint8_t>(r + 17);
    p.gps_time = l.at<double>(r + 22);
    out.push_back(p);
  }
  return out;
}

}  // namespace wl::test
