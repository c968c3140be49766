#include "core/registration/voxel_map.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/common/error.hpp"
#include "core/geometry/voxel_key.hpp"
#include "core/registration/cached_normal.hpp"
#include "core/registration/rigid_solvers.hpp"

namespace wl {
namespace {

std::size_t nextPow2(std::size_t v) {
  std::size_t p = 16;
  while (p < v) p <<= 1;
  return p;
}

}  // namespace

inline std::int64_t VoxelMap::findPacked(std::uint64_t packed) const {
  std::uint64_t h = hashVoxelKey(packed) & slot_mask_;
  while (true) {
    const Slot& s = slots_[h];
    if (s.key == packed) return s.voxel;
    if (s.key == kEmpty) return -1;
    h = (h + 1) & slot_mask_;
  }
}

VoxelMap::VoxelMap(double voxel_size_m, int max_points_per_voxel)
    : voxel_size_m_(voxel_size_m),
      inv_voxel_size_(static_cast<float>(1.0 / voxel_size_m)),
      max_points_(max_points_per_voxel) {
  if (!(voxel_size_m > 0.0) || !std::isfinite(voxel_size_m))
    throw UsageError("VoxelMap: voxel size must be a positive number of metres, got " +
                     std::to_string(voxel_size_m));
  if (max_points_per_voxel < 1 || max_points_per_voxel > 65535)
    throw UsageError("VoxelMap: max points per voxel must be in 1..65535, got " +
                     std::to_string(max_points_per_voxel));
  rehash(1024);
}

void VoxelMap::clear() {
  keys_.clear();
  counts_.clear();
  points_.clear();
  normal_state_.clear();
  normals_.clear();
  point_count_ = 0;
  rehash(1024);
}

void VoxelMap::rehash(std::size_t min_slots) {
  const std::size_t n = nextPow2(std::max(min_slots, keys_.size() * 2 + 2));
  slots_.assign(n, Slot{});
  slot_mask_ = n - 1;
  for (std::uint32_t v = 0; v < keys_.size(); ++v) {
    std::uint64_t h = hashVoxelKey(keys_[v]) & slot_mask_;
    while (slots_[h].key != kEmpty) h = (h + 1) & slot_mask_;
    slots_[h] = Slot{keys_[v], v};
  }
}

std::uint32_t VoxelMap::findOrAdd(std::uint64_t packed) {
  std::uint64_t h = hashVoxelKey(packed) & slot_mask_;
  while (slots_[h].key != kEmpty) {
    if (slots_[h].key == packed) return slots_[h].voxel;
    h = (h + 1) & slot_mask_;
  }
  const auto v = static_cast<std::uint32_t>(keys_.size());
  keys_.push_back(packed);
  counts_.push_back(0);
  normal_state_.push_back(0);
  normals_.emplace_back(Eigen::Vector3f::Zero());
  points_.resize(points_.size() + static_cast<std::size_t>(max_points_));
  slots_[h] = Slot{packed, v};
  if (keys_.size() * 2 > slots_.size()) rehash(slots_.size() * 2);
  return v;
}

std::int64_t VoxelMap::findVoxel(const Eigen::Vector3i& key) const {
  if (!voxelKeyInRange(key)) return -1;
  return findPacked(packVoxelKey(key));
}

void VoxelMap::insertPoints(const std::vector<Eigen::Vector3f>& points_in_map) {
  for (const Eigen::Vector3f& p : points_in_map) {
    if (!p.allFinite()) continue;
    const VoxelKey key = voxelKeyOf(p, inv_voxel_size_);
    if (!voxelKeyInRange(key)) continue;  // > 2^20 voxels from the origin: ignored
    const std::uint32_t v = findOrAdd(packVoxelKey(key));
    std::uint16_t& c = counts_[v];
    if (c >= max_points_) continue;
    points_[static_cast<std::size_t>(v) * max_points_ + c] = p;
    ++c;
    normal_state_[v] = 0;  // the cached normal is stale
    ++point_count_;
  }
}

void VoxelMap::insert(const PointCloud& scan_in_sensor_frame, const Pose& sensor_to_map) {
  std::vector<Eigen::Vector3f> transformed;
  transformed.reserve(scan_in_sensor_frame.size());
  const Eigen::Matrix3d R = sensor_to_map.linear();
  const Eigen::Vector3d t = sensor_to_map.translation();
  for (const Eigen::Vector3f& p : scan_in_sensor_frame.points)
    transformed.push_back((R * p.cast<double>() + t).cast<float>());
  insertPoints(transformed);
}

void VoxelMap::removeFarFrom(const Eigen::Vector3d& centre, double max_distance_m) {
  const double max_d2 = max_distance_m * max_distance_m;
  std::size_t w = 0;
  point_count_ = 0;
  for (std::size_t v = 0; v < keys_.size(); ++v) {
    const Eigen::Vector3d c =
        (unpackVoxelKey(keys_[v]).cast<double>() + Eigen::Vector3d::Constant(0.5)) * voxel_size_m_;
    if ((c - centre).squaredNorm() > max_d2) continue;
    if (w != v) {
      keys_[w] = keys_[v];
      counts_[w] = counts_[v];
      normal_state_[w] = normal_state_[v];
      normals_[w] = normals_[v];
      std::copy_n(points_.begin() + static_cast<std::ptrdiff_t>(v * max_points_), max_points_,
                  points_.begin() + static_cast<std::ptrdiff_t>(w * max_points_));
    }
    point_count_ += counts_[w];
    ++w;
  }
  if (w == keys_.size()) return;
  keys_.resize(w);
  counts_.resize(w);
  normal_state_.resize(w);
  normals_.resize(w);
  points_.resize(w * static_cast<std::size_t>(max_points_));
  rehash(1024);
}

PointCloud VoxelMap::pointCloud() const {
  PointCloud out;
  out.points.reserve(point_count_);
  for (std::size_t v = 0; v < keys_.size(); ++v)
    for (int i = 0; i < counts_[v]; ++i) out.points.push_back(points_[v * max_points_ + i]);
  return out;
}

bool VoxelMap::nearest(const Eigen::Vector3f& q, float max_distance_m, Neighbour* out) const {
  // Every voxel the ball B(q, r) touches: floor((q - r)/s) .. floor((q + r)/s) per axis.
  const Eigen::Vector3f lo_f = ((q.array() - max_distance_m) * inv_voxel_size_).floor();
  const Eigen::Vector3f hi_f = ((q.array() + max_distance_m) * inv_voxel_size_).floor();
  if (!lo_f.allFinite() || !hi_f.allFinite()) return false;
  const float lim = static_cast<float>(kVoxelKeyLimit);
  if (lo_f.minCoeff() < -lim || hi_f.maxCoeff() > lim) return false;
  const Eigen::Vector3i lo = lo_f.cast<int>(), hi = hi_f.cast<int>();
  float best = max_distance_m * max_distance_m;
  bool found = false;
  const float s = static_cast<float>(voxel_size_m_);
  for (int x = lo.x(); x <= hi.x(); ++x) {
    // Squared distance from q to the slab of this voxel column, for pruning.
    const float dx = std::max({0.f, x * s - q.x(), q.x() - (x + 1) * s});
    for (int y = lo.y(); y <= hi.y(); ++y) {
      const float dy = std::max({0.f, y * s - q.y(), q.y() - (y + 1) * s});
      const float dxy = dx * dx + dy * dy;
      if (dxy > best) continue;
      for (int z = lo.z(); z <= hi.z(); ++z) {
        const float dz = std::max({0.f, z * s - q.z(), q.z() - (z + 1) * s});
        if (dxy + dz * dz > best) continue;
        const std::uint64_t packed = packVoxelKey(VoxelKey(x, y, z));
        std::uint64_t h = hashVoxelKey(packed) & slot_mask_;
        std::int64_t v = -1;
        while (true) {
          const Slot& sl = slots_[h];
          if (sl.key == packed) {
            v = sl.voxel;
            break;
          }
          if (sl.key == kEmpty) break;
          h = (h + 1) & slot_mask_;
        }
        if (v < 0) continue;
        const Eigen::Vector3f* pts = &points_[static_cast<std::size_t>(v) * max_points_];
        const int c = counts_[static_cast<std::size_t>(v)];
        for (int i = 0; i < c; ++i) {
          const float d2 = (pts[i] - q).squaredNorm();
          if (d2 <= best) {
            best = d2;
            found = true;
            out->point = pts[i];
            out->distance2 = d2;
            out->voxel = static_cast<std::uint32_t>(v);
          }
        }
      }
    }
  }
  return found;
}

int VoxelMap::within(const Eigen::Vector3f& q, float radius_m, Neighbour* out, int capacity) const {
  const Eigen::Vector3f lo_f = ((q.array() - radius_m) * inv_voxel_size_).floor();
  const Eigen::Vector3f hi_f = ((q.array() + radius_m) * inv_voxel_size_).floor();
  if (!lo_f.allFinite() || !hi_f.allFinite()) return 0;
  const float lim = static_cast<float>(kVoxelKeyLimit);
  if (lo_f.minCoeff() < -lim || hi_f.maxCoeff() > lim) return 0;
  const Eigen::Vector3i lo = lo_f.cast<int>(), hi = hi_f.cast<int>();
  const float r2 = radius_m * radius_m;
  const float s = static_cast<float>(voxel_size_m_);
  int n = 0;
  for (int x = lo.x(); x <= hi.x(); ++x) {
    const float dx = std::max({0.f, x * s - q.x(), q.x() - (x + 1) * s});
    for (int y = lo.y(); y <= hi.y(); ++y) {
      const float dy = std::max({0.f, y * s - q.y(), q.y() - (y + 1) * s});
      const float dxy = dx * dx + dy * dy;
      if (dxy > r2) continue;
      for (int z = lo.z(); z <= hi.z(); ++z) {
        const float dz = std::max({0.f, z * s - q.z(), q.z() - (z + 1) * s});
        if (dxy + dz * dz > r2) continue;
        const std::int64_t v = findPacked(packVoxelKey(VoxelKey(x, y, z)));
        if (v < 0) continue;
        const Eigen::Vector3f* pts = &points_[static_cast<std::size_t>(v) * max_points_];
        const int c = counts_[static_cast<std::size_t>(v)];
        for (int i = 0; i < c; ++i) {
          const float d2 = (pts[i] - q).squaredNorm();
          if (d2 > r2) continue;
          if (n == capacity) return capacity + 1;
          out[n].point = pts[i];
          out[n].distance2 = d2;
          out[n].voxel = static_cast<std::uint32_t>(v);
          ++n;
        }
      }
    }
  }
  return n;
}

}  // namespace wl

namespace wl {

bool VoxelMap::voxelNormal(std::uint32_t i, Eigen::Vector3f* normal) const {
  const int own_count = counts_[i];
  if (own_count == 0) return false;
  return cachedNormal(normal_state_[i], normals_[i], normal, [&](Eigen::Vector3f* nrm) {
    // Neighbourhood: points within one voxel size of this voxel's centroid.
    const Eigen::Vector3f* own = &points_[static_cast<std::size_t>(i) * max_points_];
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();
    for (int k = 0; k < own_count; ++k) centre += own[k];
    centre /= static_cast<float>(own_count);
    const float r2 = static_cast<float>(voxel_size_m_ * voxel_size_m_);
    const VoxelKey key = unpackVoxelKey(keys_[i]);
    constexpr int kMaxNeighbourhood = 256;
    Eigen::Vector3f pts[kMaxNeighbourhood];
    int n = 0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const std::int64_t v = findVoxel(key + VoxelKey(dx, dy, dz));
          if (v < 0) continue;
          const Eigen::Vector3f* p = &points_[static_cast<std::size_t>(v) * max_points_];
          for (int k = 0; k < counts_[static_cast<std::size_t>(v)] && n < kMaxNeighbourhood; ++k)
            if ((p[k] - centre).squaredNorm() <= r2) pts[n++] = p[k];
        }
    return planeNormalPca(pts, n, nrm);
  });
}

}  // namespace wl
