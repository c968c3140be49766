#include "core/sim/observed_surface.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <string>

#include "core/common/error.hpp"
#include "core/geometry/voxel_key.hpp"
#include "core/io/atomic_file.hpp"

namespace wl::sim {
namespace {

// 21 bits per axis: cells of 5 cm span +-52 km, far beyond any scene; points farther
// out share the edge cells (harmless: they are only thinned more).
std::uint64_t cellKey(const Eigen::Vector3f& p, double inv_cell) {
  constexpr std::int32_t kHalf = 1 << 20;
  VoxelKey cell;
  for (int a = 0; a < 3; ++a) {
    // floor() by truncation and a correction (std::floor is a libm call without SSE4.1,
    // and this runs once per LiDAR return); clamping first gives the same cell as
    // floor, then clamp.
    const double x =
        std::clamp(static_cast<double>(p[a]) * inv_cell, -double(kHalf), double(kHalf - 1));
    auto c = static_cast<std::int32_t>(x);
    if (static_cast<double>(c) > x) --c;
    cell[a] = c;
  }
  return packVoxelKey(cell);
}

}  // namespace

ObservedSurface::ObservedSurface(double cell_m)
    : cell_m_(cell_m),
      inv_cell_(1.0 / cell_m),
      cells_(std::size_t(1) << 16, kEmpty),
      recent_(kRecent, kEmpty) {
  if (!(cell_m > 0)) throw UsageError("ObservedSurface: cell size must be positive");
}

bool ObservedSurface::insertCell(std::uint64_t key) {
  std::size_t mask = cells_.size() - 1;
  for (std::size_t i = hashVoxelKey(key) & mask;; i = (i + 1) & mask) {
    if (cells_[i] == key) return false;
    if (cells_[i] == kEmpty) {
      cells_[i] = key;
      break;
    }
  }
  if (++cells_used_ * 2 > cells_.size()) {  // grow: rehash into twice the slots
    std::vector<std::uint64_t> old(cells_.size() * 2, kEmpty);
    old.swap(cells_);
    mask = cells_.size() - 1;
    for (std::uint64_t k : old) {
      if (k == kEmpty) continue;
      std::size_t i = hashVoxelKey(k) & mask;
      while (cells_[i] != kEmpty) i = (i + 1) & mask;
      cells_[i] = k;
    }
  }
  return true;
}

bool ObservedSurface::add(const Eigen::Vector3f& p, PointSource source) {
  ++hits_seen_;
  if (!p.allFinite()) return false;
  const std::uint64_t key = cellKey(p, inv_cell_);
  std::uint64_t& recent = recent_[hashVoxelKey(key ^ 0x9e3779b97f4a7c15ULL) & (kRecent - 1)];
  if (recent == key) return false;
  recent = key;
  if (!insertCell(key)) return false;
  cloud_.points.push_back(p);
  cloud_.source.push_back(static_cast<std::uint8_t>(source));
  return true;
}

void ObservedSurface::add(const std::vector<Eigen::Vector3f>& points, PointSource source) {
  for (const Eigen::Vector3f& p : points) add(p, source);
}

void ObservedSurface::write(const std::filesystem::path& file) const {
  // Written here rather than with writePlyCloud so that `source` is declared even when
  // nothing was observed (an empty vertex element).
  AtomicFile out(file);
  std::ostream& os = out.stream();
  os << "ply\nformat binary_little_endian 1.0\n"
     << "comment waterline truth/observed.ply: exact sensor hits on the structure, first per "
     << cell_m_ << " m cube, structure frame; source 0 LiDAR, 1 sonar\n"
     << "element vertex " << cloud_.size() << "\n"
     << "property float x\nproperty float y\nproperty float z\nproperty uchar source\nend_header\n";
  static_assert(std::endian::native == std::endian::little && sizeof(float) == 4,
                "observed.ply writer assumes a little-endian host with 4-byte floats");
  constexpr std::size_t kRecord = 13;
  std::string buf;
  buf.reserve(kRecord * 65536);
  for (std::size_t i = 0; i < cloud_.size(); ++i) {
    char rec[kRecord];
    for (int k = 0; k < 3; ++k) {
      const float v = cloud_.points[i][k];
      std::memcpy(rec + 4 * k, &v, 4);
    }
    rec[12] = static_cast<char>(cloud_.source[i]);
    buf.append(rec, kRecord);
    if (buf.size() >= kRecord * 65536) {
      os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  }
  os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  out.commit();
}

}  // namespace wl::sim
