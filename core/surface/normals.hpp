#pragma once
// Surface normals by local PCA (Hoppe et al. 1992): the normal of a point is the
// eigenvector of the smallest eigenvalue of the covariance of its k nearest neighbours
// (k-d tree: core/spatial's KdTree3f; all points in parallel: oneTBB). PCA gives a direction only;
// the sign is chosen so that the normal faces the sensor that saw the point (a LiDAR / sonar return
// comes from a surface facing its sensor), or one viewpoint.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/common/progress.hpp"
#include "core/geometry/point_cloud.hpp"

namespace wl {

struct NormalParams {
  int k_neighbours = 16;  // neighbourhood size for the covariance (>= 3)
};

struct NormalResult {
  std::size_t degenerate = 0;  // points with fewer than 3 distinct neighbours (normal +z)
  double wall_s = 0;
};

// Fills cloud.normals (unit length, unoriented: sign arbitrary). Throws UsageError for k < 3.
NormalResult estimateNormals(PointCloud& cloud, const NormalParams& params, Progress& progress);

// Flips each normal to face viewpoint: n . (viewpoint - p) >= 0.
void orientNormalsToward(PointCloud& cloud, const Eigen::Vector3d& viewpoint);
// Flips normal i to face origins[origin_index[i]] (e.g. the sensor pose of the scan that
// produced point i). origin_index.size() == cloud.size(); throws UsageError otherwise.
void orientNormalsToward(PointCloud& cloud, const std::vector<Eigen::Vector3d>& origins,
                         const std::vector<std::uint32_t>& origin_index);
// Flips normal i to face per_point_origin[i].
void orientNormalsToward(PointCloud& cloud, const std::vector<Eigen::Vector3f>& per_point_origin);

}  // namespace wl
