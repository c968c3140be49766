#pragma once
// Helpers shared by the sonar reader tests: the real files of ../shared/data, and
// Oculus messages built byte by byte from the documented layout (docs/formats.md
// "Oculus captures"), independently of the reader under test.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/io/io_test_util.hpp"

namespace wl::test {

inline const char* kOculusDir = "oculus_sonar_pings";
inline const char* kArisDir = "aris_sonar_sdk_raw_frames";

inline void putU16(std::string& b, std::size_t at, std::uint16_t v) {
  b[at] = static_cast<char>(v & 0xff);
  b[at + 1] = static_cast<char>(v >> 8);
}
inline void putU32(std::string& b, std::size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) b[at + k] = static_cast<char>((v >> (8 * k)) & 0xff);
}
inline void putF64(std::string& b, std::size_t at, double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, 8);
  for (int k = 0; k < 8; ++k) b[at + k] = static_cast<char>((u >> (8 * k)) & 0xff);
}
inline void putF32(std::string& b, std::size_t at, float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, 4);
  putU32(b, at, u);
}
inline std::uint16_t getU16(const std::string& b, std::size_t at) {
  return static_cast<std::uint16_t>(static_cast<unsigned char>(b[at]) |
                                    (static_cast<unsigned char>(b[at + 1]) << 8));
}
inline std::int16_t getI16(const std::string& b, std::size_t at) {
  return static_cast<std::int16_t>(getU16(b, at));
}

// What a synthetic SimplePingResult holds.
struct SynthPing {
  int version = 1;  // 1 or 2
  int beams = 4, bins = 3, bytes = 1;
  bool gain = false;
  std::uint32_t ping_id = 7;
  double sound_speed = 1480, range_resolution = 0.01, frequency = 1.2e6;
  std::vector<float> gains;           // per row when gain is set
  std::vector<std::uint16_t> pixels;  // bins x beams; default: a ramp
  std::uint16_t msg_id = 35;
};

// The fields' offsets of v1 / v2 (OculusSimplePingResult / OculusSimplePingResult2).
struct SynthLayout {
  std::size_t fixed, ping_id, frequency, sos, data_size, res, n_ranges, n_beams, img_off, img_size,
      msg_size;
};
inline SynthLayout synthLayout(int version) {
  if (version == 2) return {202, 89, 97, 145, 161, 162, 170, 172, 190, 194, 198};
  return {122, 53, 61, 85, 97, 98, 106, 108, 110, 114, 118};
}

// One whole message: header, fire message, result, bearings (-beams..beams x 0.5 deg),
// a 64-byte gap, then the image.
inline std::string oculusMessage(const SynthPing& s) {
  const SynthLayout L = synthLayout(s.version);
  const std::size_t row = static_cast<std::size_t>(s.beams) * s.bytes + (s.gain ? 4 : 0);
  const std::size_t img_off = L.fixed + 2 * s.beams + 64;
  const std::size_t img_size = row * s.bins;
  std::string b(img_off + img_size, '\0');
  putU16(b, 0, 0x4F53);
  putU16(b, 2, 0x1ED4);
  putU16(b, 6, s.msg_id);
  putU16(b, 8, static_cast<std::uint16_t>(s.version == 2 ? 2 : 0));
  putU32(b, 10, static_cast<std::uint32_t>(b.size() - 16));
  b[16] = 2;                                                                          // master mode
  b[20] = static_cast<char>(0x19 | (s.bytes == 2 ? 0x02 : 0) | (s.gain ? 0x04 : 0));  // flags
  putF64(b, 21, 5.0);   // range, metres
  putF64(b, 29, 40.0);  // gain percent
  putU32(b, L.ping_id, s.ping_id);
  putF64(b, L.frequency, s.frequency);
  putF64(b, L.sos, s.sound_speed);
  b[L.data_size] = static_cast<char>(s.bytes - 1);
  putF64(b, L.res, s.range_resolution);
  putU16(b, L.n_ranges, static_cast<std::uint16_t>(s.bins));
  putU16(b, L.n_beams, static_cast<std::uint16_t>(s.beams));
  putU32(b, L.img_off, static_cast<std::uint32_t>(img_off));
  putU32(b, L.img_size, static_cast<std::uint32_t>(img_size));
  putU32(b, L.msg_size, static_cast<std::uint32_t>(b.size()));
  for (int k = 0; k < s.beams; ++k)
    putU16(b, L.fixed + 2 * k, static_cast<std::uint16_t>((-s.beams + 2 * k) * 50));
  for (int r = 0; r < s.bins; ++r) {
    std::size_t at = img_off + r * row;
    if (s.gain) {
      putF32(b, at, s.gains.at(r));
      at += 4;
    }
    for (int k = 0; k < s.beams; ++k) {
      const std::size_t i = static_cast<std::size_t>(r) * s.beams + k;
      const std::uint16_t v =
          s.pixels.empty() ? static_cast<std::uint16_t>((i * 37) % 251) : s.pixels[i];
      if (s.bytes == 2)
        putU16(b, at + 2 * k, v);
      else
        b[at + k] = static_cast<char>(v);
    }
  }
  return b;
}

}  // namespace wl::test
