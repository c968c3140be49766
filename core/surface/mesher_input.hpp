#pragma once
// What the mesher is given (seed paper Sec. 4.2, Figs. 13-16; docs/pipeline.md "Mesh"):
// points on the structure's surface with normals that face the sensors that saw them.
// Two inputs, both built from the fused occupancy grid:
// - occupied voxels (the paper's input, mesh_input = occupied_voxels): the centres of
//   the surface voxels, each normal facing the mean direction toward the sensors whose
//   rays ended in that voxel;
// - the occupancy-filtered dense cloud (mesh_input = filtered_dense): the dense points
//   whose voxel is a surface voxel, fed scan by scan (the cloud is never held whole),
//   thinned to one centroid per cell (core/surface/cell_thinning), each normal facing the
//   mean direction toward the sensor origins of its cell's points.
// Surface voxels are the occupied voxels at the threshold without
//  - voxels no ray ended in: below prob_miss a threshold also takes voxels that only rays
//    passed through (observed free a few times); they are free space, not surface;
//  - voxels in clusters of fewer than min_cluster_voxels (two voxels joined when at most
//    cluster_reach_voxels apart on every axis): sparse spurious returns (foam and glints
//    on the water) far from the structure, which Poisson would otherwise inflate into
//    blobs metres from any truth surface.
// A normal whose view directions cancel (hits from opposite sides) faces the nearest
// trajectory pose instead (counted in orientation_fallbacks).
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <vector>

#include "core/common/progress.hpp"
#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"
#include "core/occupancy/view_directions.hpp"
#include "core/surface/cell_thinning.hpp"
#include "core/surface/normals.hpp"

namespace wl {

struct SurfaceVoxelParams {
  double voxel_m = 0;                   // the fused tree's resolution (occupancy's voxel_m)
  std::size_t min_cluster_voxels = 10;  // mesh_min_cluster_voxels (<= 1: keep every cluster)
  int cluster_reach_voxels = 2;         // mesh_cluster_reach_voxels
};

// How the input was built: the mesh stage's summary (docs/contract.md, report.json).
struct MesherInputStats {
  std::size_t occupied_voxels = 0;        // at the threshold (occupancy.ply)
  std::size_t unhit_voxels = 0;           // left out: no ray ended in them
  std::size_t small_cluster_voxels = 0;   // left out: min_cluster_voxels
  std::size_t filtered_points = 0;        // filtered_dense: dense points in surface voxels
  double thinning_cell_m = 0;             // filtered_dense: their thinning cell
  std::size_t degenerate_normals = 0;     // fewer than 3 distinct neighbours
  std::size_t orientation_fallbacks = 0;  // oriented toward the nearest pose instead
};
// The report's keys for the stats (occupied_voxels, unhit_voxels_dropped, ...).
nlohmann::json toJson(const MesherInputStats& s);

struct MesherInput {
  PointCloud cloud;  // with oriented normals
  MesherInputStats stats;
};

// The surface voxels among the occupied ones: their centres and packed OctoMap keys
// (core/occupancy/octree_key.hpp), in the order of occupied_centres.
struct SurfaceVoxels {
  std::vector<Eigen::Vector3f> centres;
  std::vector<std::uint64_t> keys;
};
SurfaceVoxels surfaceVoxels(std::span<const Eigen::Vector3f> occupied_centres,
                            const ViewDirections& dirs, const SurfaceVoxelParams& params,
                            MesherInputStats& stats, const Progress& progress = Progress::null());

// mesh_input = occupied_voxels: the surface voxels' centres with normals (progress: the
// normal estimation's). poses: the trajectory, for the orientation fallback.
MesherInput occupiedVoxelInput(const SurfaceVoxels& surface, const ViewDirections& dirs,
                               const Trajectory& poses, const NormalParams& normals,
                               const MesherInputStats& stats, Progress& progress);

// mesh_input = filtered_dense, built scan by scan: add() every dense scan (map-frame points
// and the sensor origin), then finish().
class FilteredDenseInput {
 public:
  // surface: surfaceVoxels() of the same grid; thinning_cell_m > 0 (denseThinningCell).
  FilteredDenseInput(const SurfaceVoxels& surface, double voxel_m, double thinning_cell_m,
                     const MesherInputStats& stats);
  ~FilteredDenseInput();
  FilteredDenseInput(const FilteredDenseInput&) = delete;
  FilteredDenseInput& operator=(const FilteredDenseInput&) = delete;

  void add(std::span<const Eigen::Vector3f> points, const Eigen::Vector3d& origin_m);
  // The thinned cloud with oriented normals (progress: the normal estimation's).
  MesherInput finish(const Trajectory& poses, const NormalParams& normals, Progress& progress);

 private:
  struct Keys;
  std::unique_ptr<Keys> keys_;
  CellThinning thin_;
  MesherInputStats stats_;
};

// Cell of the filtered_dense thinning: half the occupancy voxel (two samples per voxel
// along a surface: the finest detail the filter decides on, at the sampling rate Nyquist
// asks for), for ball pivoting also at most half the smallest ball radius (samples well
// within one ball: it must not fall through). smallest_ball_m <= 0: no ball.
double denseThinningCell(double voxel_m, double smallest_ball_m);

}  // namespace wl
