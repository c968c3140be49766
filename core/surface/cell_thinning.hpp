#pragma once
// Thinning of a dense cloud to a mesh resolution: the centroid of the points in each
// cubic cell of side cell_m (the voxel-grid filter, as PCL's pcl::VoxelGrid), fed point
// by point so that a cloud streamed scan by scan is never held in full.
//
// Each point may carry a view direction (unit vector from the point toward the sensor
// that saw it); a cell keeps their sum, so the thinned point's normal can still be
// oriented toward the sensors (a sum near zero: the cell was seen from opposite sides).
//
// Why: ball pivoting and Poisson need about one sample per ball radius / octree leaf;
// a LiDAR dense cloud holds tens of points per such cell, whose noise only slows the
// meshers (a large ball over noisy points fails almost every seed) without adding
// detail the mesh resolution can show. Centroids also average the range noise.
#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace wl {

class CellThinning {
 public:
  // cell_m > 0 and finite (UsageError otherwise). Cells are indexed from the origin.
  explicit CellThinning(double cell_m);

  double cellSize() const { return cell_m_; }
  // Adds one point (non-finite points and points beyond +-2^20 cells are skipped and
  // counted in skipped()).
  void add(const Eigen::Vector3f& p, const Eigen::Vector3f& view_dir = Eigen::Vector3f::Zero());
  std::size_t pointsAdded() const { return added_; }
  std::size_t skipped() const { return skipped_; }
  std::size_t cells() const { return cells_.size(); }

  struct Result {
    std::vector<Eigen::Vector3f> points;     // one centroid per non-empty cell
    std::vector<Eigen::Vector3f> view_dirs;  // sum of the cell's view directions
    std::vector<std::uint32_t> counts;       // points per cell
  };
  // The cells in ascending cell-key order (deterministic: independent of the order in
  // which the points were added).
  Result result() const;

 private:
  struct Acc {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Vector3f dir = Eigen::Vector3f::Zero();
    std::uint32_t count = 0;
  };
  double cell_m_;
  double inv_cell_;
  std::unordered_map<std::uint64_t, Acc> cells_;
  std::size_t added_ = 0, skipped_ = 0;
};

}  // namespace wl
