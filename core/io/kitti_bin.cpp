#include "core/io/kitti_bin.hpp"

#include <cmath>
#include <cstring>

#include "core/common/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/mapped_file.hpp"

namespace wl {

PointCloud readKittiBin(const std::filesystem::path& file) {
  ReadStats stats;
  return readKittiBin(file, stats);
}

PointCloud readKittiBin(const std::filesystem::path& file, ReadStats& stats) {
  const MappedFile map(file);
  return readKittiBin(map, stats);
}

PointCloud readKittiBin(const MappedFile& map, ReadStats& stats) {
  constexpr std::size_t kRecord = 16;  // float32 x y z intensity
  const std::filesystem::path& file = map.path();
  stats = {};
  stats.format = "kitti bin";
  if (map.size() == 0) throw InputError(file, "empty file (a KITTI .bin holds 16-byte records)", 0);
  if (map.size() % kRecord != 0) {
    const std::size_t whole = map.size() / kRecord;
    throw InputError(file,
                     "size " + std::to_string(map.size()) +
                         " bytes is not a multiple of 16 (float32 x y z intensity): the last "
                         "record is truncated",
                     whole * kRecord, whole);
  }
  const std::size_t n = map.size() / kRecord;
  stats.points_in_file = n;
  PointCloud cloud;
  cloud.points.resize(n);
  cloud.intensity.resize(n);
  std::size_t kept = 0;
  const char* p = map.data();
  for (std::size_t i = 0; i < n; ++i, p += kRecord) {
    float v[4];
    std::memcpy(v, p, sizeof v);
    if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]))) continue;
    cloud.points[kept] = Eigen::Vector3f(v[0], v[1], v[2]);
    cloud.intensity[kept] = v[3];
    ++kept;
  }
  stats.dropped_non_finite = n - kept;
  cloud.points.resize(kept);
  cloud.intensity.resize(kept);
  return cloud;
}

void writeKittiBin(const std::filesystem::path& file, const PointCloud& c) {
  c.checkConsistent();
  AtomicFile out(file);
  std::vector<float> buf(c.size() * 4);
  for (std::size_t i = 0; i < c.size(); ++i) {
    buf[4 * i + 0] = c.points[i].x();
    buf[4 * i + 1] = c.points[i].y();
    buf[4 * i + 2] = c.points[i].z();
    buf[4 * i + 3] = c.hasIntensity() ? c.intensity[i] : 0.0f;
  }
  out.stream().write(reinterpret_cast<const char*>(buf.data()),
                     static_cast<std::streamsize>(buf.size() * sizeof(float)));
  out.commit();
}

}  // namespace wl
