#pragma once
// Fusion of registered scans into an OctoMap OcTree (seed paper Algorithm 2 line 10,
// "OccupancyGrid = Octomap(DenseMergedData)"; Algorithm 3 line 12 for sonar), every
// point's ray cast from the sensor origin of its own scan.
//
// Identity guarantee: after inserting the same scans in the same order, the tree is the
// one octomap::OcTree::insertPointCloud(cloud, origin, max_range, lazy_eval = false,
// discretize = false) builds (same leaves, depths, log-odds and node count): per scan
// the same free and occupied key sets (scan_keys.hpp) and the same per-key update
// (batch_update.hpp), computed on all cores instead of one. The one deliberate
// difference, only when surface normals are given (useGrazingGuard), is the grazing-ray
// rule of docs/occupancy.md.
#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <vector>

#include "core/common/progress.hpp"
#include "core/geometry/point_cloud.hpp"
#include "core/occupancy/occupancy_params.hpp"

namespace wl {

namespace occupancy_detail {
class ScanKeyComputer;
class GrazingGuard;
}  // namespace occupancy_detail

// One scan of the dense cloud: points [begin, begin + count) of the cloud, all in the map
// frame, seen from origin_m (the scan pose's translation).
struct ScanSpan {
  std::size_t begin = 0;
  std::size_t count = 0;
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();
};

struct OccupancyFusionStats {
  std::uint64_t scans = 0;
  std::uint64_t rays = 0;          // points inserted
  std::uint64_t clipped_rays = 0;  // longer than max_range_m (free up to it, no hit)
  std::uint64_t out_of_map = 0;    // ray skipped: origin or end beyond OctoMap's key range
  std::uint64_t ray_voxels = 0;    // voxels traversed, repeats included
  std::uint64_t free_updates = 0;  // miss updates applied (one per voxel per scan)
  std::uint64_t occupied_updates = 0;
  std::uint64_t spared_voxels = 0;  // free updates withheld by the grazing rule
  double keys_s = 0;                // wall time of the ray/key phase
  double update_s = 0;              // wall time of the tree update phase
};
// The occupancy stage's fusion counts and phase times (report.json, docs/contract.md).
nlohmann::json toJson(const OccupancyFusionStats& s);

class OccupancyFusion {
 public:
  explicit OccupancyFusion(const OccupancyParams& params);
  ~OccupancyFusion();
  OccupancyFusion(OccupancyFusion&&) noexcept;
  OccupancyFusion& operator=(OccupancyFusion&&) noexcept;

  // Inserts one scan: points in the map frame, origin = its sensor position. Scans are
  // not commutative (clamping), so insert them in acquisition order. Reports progress
  // as (point, points) of this scan; throws CancelledError when cancelled, in which case
  // the tree holds every earlier scan completely and none of this one.
  void insertScan(std::span<const Eigen::Vector3f> points_in_map, const Eigen::Vector3d& origin_m,
                  Progress& progress = Progress::null());
  void insertScan(const PointCloud& points_in_map, const Eigen::Vector3d& origin_m,
                  Progress& progress = Progress::null());

  // The voxels the grazing rule protects, built over the whole dense cloud with this
  // fusion's tree (not owned; must outlive the fusion): from now on the rule of params()
  // applies. Without them (the default), every scan updates the tree as insertPointCloud
  // would.
  void useGrazingGuard(const occupancy_detail::GrazingGuard* guard) { guard_ = guard; }

  const octomap::OcTree& tree() const { return *tree_; }
  octomap::OcTree& tree() { return *tree_; }
  // Hands the tree over; this object is then empty and must not be used again.
  std::unique_ptr<octomap::OcTree> releaseTree();
  const OccupancyParams& params() const { return params_; }
  const OccupancyFusionStats& stats() const { return stats_; }

 private:
  OccupancyParams params_;
  std::unique_ptr<octomap::OcTree> tree_;
  std::unique_ptr<occupancy_detail::ScanKeyComputer> keys_;
  OccupancyFusionStats stats_;
  const occupancy_detail::GrazingGuard* guard_ = nullptr;
};

struct OccupancyResult {
  std::unique_ptr<octomap::OcTree> tree;
  OccupancyFusionStats stats;
};

// Fuses the scans of a dense cloud in order; progress is (points done, total points)
// with stage "occupancy".
OccupancyResult fuseOccupancy(const PointCloud& dense, const std::vector<ScanSpan>& scans,
                              const OccupancyParams& params, Progress& progress = Progress::null());

// The reference: OctoMap's own single-threaded insertPointCloud on the same input
// (tests and benchmarks compare against it).
std::unique_ptr<octomap::OcTree> fuseOccupancyWithOctomap(const PointCloud& dense,
                                                          const std::vector<ScanSpan>& scans,
                                                          const OccupancyParams& params);

}  // namespace wl
