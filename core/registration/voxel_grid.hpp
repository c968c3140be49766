#pragma once
// Seed paper Sec. 4.2 spatial sub-sampling: "discretizing the bounding box of the point
// cloud into a regular grid ... all the points inside a single grid cell are represented
// by a single point". One point per occupied cell of size s: the centroid.
//
// The grid is anchored at the origin of the cloud's frame: cell index = floor(x * (1/s))
// per axis, computed in float (cell (i,j,k) covers about [i*s,(i+1)*s)), so sub-sampling
// two clouds of the same frame gives the same cells. This is also pcl::VoxelGrid's cell
// assignment (PCL 1.13 offsets its indices by floor(min/s) but the cell boundaries are the
// same multiples of s), so the two agree point for point (tests/registration checks it).
#include "core/geometry/point_cloud.hpp"

namespace wl {

struct VoxelDownsampleStats {
  std::size_t input_points = 0;
  std::size_t skipped_non_finite = 0;  // NaN/inf points, ignored
  std::size_t occupied_cells = 0;      // = output points
};

// Returns one point per occupied cell: the centroid of the cell's finite points (computed
// in double). Channels: intensity = mean, normals = normalised mean (zero when the mean
// vanishes), source = source of the cell's first input point; timestamp_s is copied.
// Output points are ordered by cell key (x, then y, then z): deterministic.
// Throws wl::UsageError when cell_size_m <= 0 or a point lies more than
// 2^20 cells from the origin (the packed-key range).
PointCloud voxelDownsample(const PointCloud& cloud, double cell_size_m,
                           VoxelDownsampleStats* stats = nullptr);

}  // namespace wl
