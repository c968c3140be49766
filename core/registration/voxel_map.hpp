#pragma once
// The registration target of Algorithm 1 (seed paper Sec. 4.2): the merged, sub-sampled
// map, stored as hashed voxels holding at most N points each (the idea of KISS-ICP's
// VoxelHashMap). Bounded: insert() stops adding to a full voxel and removeFarFrom()
// drops voxels far from the vehicle, so the cost of a query never grows with the mission.
//
// Nearest-neighbour queries are exact with respect to the stored points: a query of
// radius r visits every voxel the ball of radius r touches, i.e. at most 2x2x2 voxels
// when r <= voxel size (the recommended setting) and ceil(2r/s)+1 per axis beyond.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"

namespace wl {

class VoxelMap {
 public:
  explicit VoxelMap(double voxel_size_m, int max_points_per_voxel = 20);

  void clear();
  // Transforms the scan's finite points with sensor_to_map, then adds each to its voxel
  // unless the voxel already holds max_points_per_voxel points.
  void insert(const PointCloud& scan_in_sensor_frame, const Pose& sensor_to_map);
  void insertPoints(const std::vector<Eigen::Vector3f>& points_in_map);
  // Removes every voxel whose centre is farther than max_distance_m from centre.
  void removeFarFrom(const Eigen::Vector3d& centre, double max_distance_m);

  std::size_t size() const { return point_count_; }  // stored points
  std::size_t voxelCount() const { return keys_.size(); }
  bool empty() const { return point_count_ == 0; }
  double voxelSize() const { return voxel_size_m_; }
  int maxPointsPerVoxel() const { return max_points_; }
  // All stored points, voxel by voxel.
  PointCloud pointCloud() const;

  struct Neighbour {
    Eigen::Vector3f point = Eigen::Vector3f::Zero();
    float distance2 = 0;      // squared distance to the query, m^2
    std::uint32_t voxel = 0;  // index for voxelPoints()
  };
  // Nearest stored point within max_distance_m of query (exact). False if none.
  bool nearest(const Eigen::Vector3f& query, float max_distance_m, Neighbour* out) const;
  // Every stored point within radius_m of query (inclusive), voxel by voxel in the order
  // nearest() visits them; stores up to capacity in out and returns how many there are,
  // or capacity + 1 as soon as there are more (the caller then uses nearest()).
  int within(const Eigen::Vector3f& query, float radius_m, Neighbour* out, int capacity) const;
  // The points of voxel index i (0 <= i < voxelCount()), for local PCA.
  const Eigen::Vector3f* voxelPoints(std::uint32_t i, int* count) const {
    *count = counts_[i];
    return &points_[static_cast<std::size_t>(i) * max_points_];
  }
  // Voxel index of a key, or -1.
  std::int64_t findVoxel(const Eigen::Vector3i& key) const;
  // Local plane normal at voxel i for point-to-plane ICP: PCA of the stored points within
  // one voxel size of the voxel's centroid (searching the 27 voxels around it), so a plane
  // sampled by sparse LiDAR rings still spans several rings. False when that set is not a
  // reliable plane (planeNormalPca). Computed on first use and cached until the voxel
  // itself receives points (a neighbour's new points do not invalidate it). Safe to call
  // from many threads at once; not concurrently with insert/remove/clear.
  bool voxelNormal(std::uint32_t i, Eigen::Vector3f* normal) const;

 private:
  std::uint32_t findOrAdd(std::uint64_t packed);
  std::int64_t findPacked(std::uint64_t packed) const;  // voxel index or -1
  void rehash(std::size_t min_slots);

  double voxel_size_m_;
  float inv_voxel_size_;
  int max_points_;
  std::size_t point_count_ = 0;
  // Voxels: packed key, point count and a fixed block of max_points_ points each.
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint16_t> counts_;
  std::vector<Eigen::Vector3f> points_;
  // Cached normals: state 0 = not computed, 1 = being computed, 2 = plane, 3 = no plane
  // (accessed through std::atomic_ref by concurrent readers).
  mutable std::vector<std::uint8_t> normal_state_;
  mutable std::vector<Eigen::Vector3f> normals_;
  // Open-addressing hash table (linear probing, 2^n slots, load <= 1/2).
  struct Slot {
    std::uint64_t key = kEmpty;
    std::uint32_t voxel = 0;
  };
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  std::vector<Slot> slots_;
  std::uint64_t slot_mask_ = 0;
};

}  // namespace wl
