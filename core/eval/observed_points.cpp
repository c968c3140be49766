#include "core/eval/observed_points.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <string>

#include "core/common/error.hpp"
#include "core/io/ply.hpp"
#include "core/io/read_stats.hpp"

namespace wl {
namespace {

// The layout the simulator writes (core/sim/observed_surface.cpp): binary little endian,
// one vertex element of float x, y, z and uchar source, 13 bytes per record.
constexpr const char* kCanonicalProperties =
    "property float x\nproperty float y\nproperty float z\nproperty uchar source\nend_header\n";
constexpr std::size_t kRecordBytes = 13;

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (!in || ec) throw InputError(file, "cannot open the file");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size)))
    throw InputError(file, "cannot read the file", static_cast<std::uint64_t>(in.gcount()));
  return bytes;
}

// Offset of the first data byte when the file has the canonical layout, else npos.
std::size_t canonicalDataOffset(const std::string& bytes) {
  const std::size_t end = bytes.find("end_header\n");
  if (end == std::string::npos) return std::string::npos;
  const std::string header = bytes.substr(0, end + 11);
  if (header.find("\nformat binary_little_endian 1.0\n") == std::string::npos)
    return std::string::npos;
  const std::size_t elem = header.find("\nelement ");
  if (elem == std::string::npos || header.find("\nelement ", elem + 1) != std::string::npos)
    return std::string::npos;
  const std::size_t line_end = header.find('\n', elem + 1);
  if (header.compare(elem + 1, 15, "element vertex ") != 0) return std::string::npos;
  if (header.compare(line_end + 1, std::string::npos, kCanonicalProperties) != 0)
    return std::string::npos;
  return end + 11;
}

// Byte-exact checks of a canonical file: size, finite coordinates, source 0 or 1.
ObservedPoints decodeCanonical(const std::filesystem::path& file, const std::string& bytes,
                               std::size_t data, std::uint64_t n) {
  const std::uint64_t expected = data + n * kRecordBytes;
  if (bytes.size() < expected)
    throw InputError(file,
                     "truncated: " + std::to_string(n) + " vertex records declared, " +
                         std::to_string((bytes.size() - data) / kRecordBytes) + " present",
                     bytes.size());
  if (bytes.size() > expected)
    throw InputError(file,
                     std::to_string(bytes.size() - expected) + " bytes after the last of " +
                         std::to_string(n) + " vertex records (corrupt or concatenated file)",
                     expected);
  ObservedPoints out;
  out.points.resize(n);
  for (std::uint64_t i = 0; i < n; ++i) {
    const std::size_t at = data + i * kRecordBytes;
    float v[3];
    std::memcpy(v, bytes.data() + at, sizeof v);
    const Eigen::Vector3f p(v[0], v[1], v[2]);
    if (!p.allFinite()) throw InputError(file, "vertex has a non-finite coordinate", at, i);
    const auto source = static_cast<std::uint8_t>(bytes[at + 12]);
    if (source > 1)
      throw InputError(file, "source " + std::to_string(source) + " (expected 0 LiDAR or 1 sonar)",
                       at + 12, i);
    out.points[i] = p;
    (source == 0 ? out.lidar : out.sonar)++;
  }
  return out;
}

}  // namespace

ObservedPoints readObservedPly(const std::filesystem::path& file) {
  // Header, encodings and truncation: core/io's PLY reader names the offset.
  ReadStats stats;
  const PointCloud cloud = readPlyCloud(file, stats);
  if (stats.points_in_file > 0 && !cloud.hasSource() &&
      stats.dropped_non_finite < stats.points_in_file)
    throw InputError(
        file, "vertex element has no property 'source' (0 LiDAR, 1 sonar); not an observed.ply", 0);
  const std::string bytes = slurp(file);
  if (const std::size_t data = canonicalDataOffset(bytes); data != std::string::npos)
    return decodeCanonical(file, bytes, data, stats.points_in_file);
  // Any other valid PLY layout (ascii, other property order): record-level checks only.
  if (stats.dropped_non_finite > 0)
    throw InputError(
        file, std::to_string(stats.dropped_non_finite) + " vertices have a non-finite coordinate");
  ObservedPoints out;
  out.points = cloud.points;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const std::uint8_t s = cloud.hasSource() ? cloud.source[i] : 0;
    if (s > 1)
      throw InputError(file, "source " + std::to_string(s) + " (expected 0 LiDAR or 1 sonar)",
                       std::nullopt, i);
    (s == 0 ? out.lidar : out.sonar)++;
  }
  return out;
}

}  // namespace wl
