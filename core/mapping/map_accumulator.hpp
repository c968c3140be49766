#pragma once
// The output map of Algorithm 1 (map.ply): the union of every used, sub-sampled scan in
// the map frame, re-gridded at the cell size s so that it grows with the structure's
// surface, not with the mission's length (one centroid per occupied cell).
#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>

#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"

namespace wl {

class MapAccumulator {
 public:
  explicit MapAccumulator(double cell_size_m);
  // Adds the points of scan (sensor frame) transformed by sensor_to_map.
  void add(const PointCloud& scan, const Pose& sensor_to_map);
  std::size_t cells() const { return cells_.size(); }
  // Centroids (and mean intensity when the scans had intensity), ordered by cell key.
  PointCloud cloud() const;

 private:
  struct Cell {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double intensity = 0;
    std::uint32_t count = 0;
  };
  double cell_size_m_;
  bool has_intensity_ = false;
  std::unordered_map<std::uint64_t, Cell> cells_;
};

}  // namespace wl
