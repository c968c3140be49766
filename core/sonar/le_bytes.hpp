#pragma once
// Little-endian field reads at explicit byte offsets for the sonar readers (the Oculus
// network messages are little-endian; docs/formats.md). Each value is assembled from
// its bytes, so no struct is laid over the data and neither alignment nor the host's
// byte order matters. The caller has checked that the bytes are there.
#include <bit>
#include <cstdint>

namespace wl::sonar::le {

inline std::uint8_t u8(const char* p) { return static_cast<std::uint8_t>(p[0]); }

inline std::uint16_t u16(const char* p) {
  return static_cast<std::uint16_t>(u8(p) | (u8(p + 1) << 8));
}

inline std::int16_t i16(const char* p) { return std::bit_cast<std::int16_t>(u16(p)); }

inline std::uint32_t u32(const char* p) {
  return static_cast<std::uint32_t>(u16(p)) | (static_cast<std::uint32_t>(u16(p + 2)) << 16);
}

inline std::uint64_t u64(const char* p) {
  return static_cast<std::uint64_t>(u32(p)) | (static_cast<std::uint64_t>(u32(p + 4)) << 32);
}

inline float f32(const char* p) { return std::bit_cast<float>(u32(p)); }

inline double f64(const char* p) { return std::bit_cast<double>(u64(p)); }

}  // namespace wl::sonar::le
