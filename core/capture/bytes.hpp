#pragma once
// Integer and float reads at explicit byte offsets, little- or big-endian, for the
// capture readers: pcap headers come in either byte order, network headers are
// big-endian, Velodyne and Ouster payloads little-endian. Each value is assembled from
// its bytes, so neither alignment nor the host's byte order matters. The caller has
// checked that the bytes are there.
#include <bit>
#include <cstdint>

namespace wl::capture {

inline std::uint8_t u8(const char* p) { return static_cast<std::uint8_t>(p[0]); }

inline std::uint16_t le16(const char* p) {
  return static_cast<std::uint16_t>(u8(p) | (u8(p + 1) << 8));
}
inline std::uint32_t le32(const char* p) {
  return static_cast<std::uint32_t>(le16(p)) | (static_cast<std::uint32_t>(le16(p + 2)) << 16);
}
inline std::uint64_t le64(const char* p) {
  return static_cast<std::uint64_t>(le32(p)) | (static_cast<std::uint64_t>(le32(p + 4)) << 32);
}
inline std::uint16_t be16(const char* p) {
  return static_cast<std::uint16_t>((u8(p) << 8) | u8(p + 1));
}
inline std::uint32_t be32(const char* p) {
  return (static_cast<std::uint32_t>(be16(p)) << 16) | be16(p + 2);
}
inline std::uint64_t be64(const char* p) {
  return (static_cast<std::uint64_t>(be32(p)) << 32) | be32(p + 4);
}
inline float lef32(const char* p) { return std::bit_cast<float>(le32(p)); }

// Reads in a byte order chosen at run time (a pcap file's own order).
struct Endian {
  bool big = false;
  std::uint16_t u16(const char* p) const { return big ? be16(p) : le16(p); }
  std::uint32_t u32(const char* p) const { return big ? be32(p) : le32(p); }
  std::uint64_t u64(const char* p) const { return big ? be64(p) : le64(p); }
};

}  // namespace wl::capture
