#include "bench/registration/basin_methods.hpp"

#include "core/registration/icp.hpp"
#include "core/registration/voxel_map.hpp"

namespace wl::basin {
namespace {

// The pipeline's ICP settings (parameter table defaults) with the pair's lengths scaled.
IcpParams pipelineIcp(const BasinPair& pair, const Start& s) {
  IcpParams p = pair.params->fine.icp;
  p.max_correspondence_m = s.bound_m;
  p.max_iterations = s.max_iterations;
  p.kernel_scale_m *= pair.length_scale;
  p.convergence_translation_m *= pair.length_scale;
  p.overlap_distance_m *= pair.length_scale;
  return p;
}

// (a) point-to-plane against the target cloud (k-d tree, PCA normals of 20 neighbours),
// with the pipeline's kernel (Huber 0.1 m), damping, step clamp and point rows.
Pose wlPlaneKdTree(const BasinPair& pair, const Start& s) {
  return icp(pair.target, pair.source, s.initial, pipelineIcp(pair, s)).transform;
}

// (b) the pipeline's fine stage: the same ICP against a VoxelMap of the target scan
// (map_voxel_m 0.5 m, map_points_per_voxel 30; bunny scaled), built inside the call.
Pose wlPlaneVoxelMap(const BasinPair& pair, const Start& s) {
  VoxelMap map(pair.params->map.voxel_m * pair.length_scale, pair.params->map.points_per_voxel);
  map.insert(pair.target, Pose::Identity());
  return icp(map, pair.source, s.initial, pipelineIcp(pair, s)).transform;
}

// (c) Eq. (1) as the paper has it: point-to-point, no kernel (a Huber scale of 0.1 m is
// below the ~0.2 m residuals ring sampling leaves, see docs/registration.md).
Pose wlPointKdTree(const BasinPair& pair, const Start& s) {
  IcpParams p = pipelineIcp(pair, s);
  p.metric = IcpMetric::PointToPoint;
  p.kernel = RobustKernel::None;
  return icp(pair.target, pair.source, s.initial, p).transform;
}

// (d) plane-to-plane (generalized ICP) against the VoxelMap: the fine stage with
// icp_metric = plane_to_plane.
Pose wlGicpVoxelMap(const BasinPair& pair, const Start& s) {
  VoxelMap map(pair.params->map.voxel_m * pair.length_scale, pair.params->map.points_per_voxel);
  map.insert(pair.target, Pose::Identity());
  IcpParams p = pipelineIcp(pair, s);
  p.metric = IcpMetric::PlaneToPlane;
  return icp(map, pair.source, s.initial, p).transform;
}

// (e) the whole per-scan registration of Algorithm 1 (attitude search, coarse stage, fine
// stage with hypotheses, rejection) with the target scan as the map and the start as the
// prediction (LiDAR pairs only). A rejected registration returns the start.
Pose wlFullRegistration(const BasinPair& pair, const Start& s) {
  if (!pair.target_scan || !pair.source_scan) return s.initial;
  OnlineRegistration reg(*pair.params);
  reg.add(*pair.target_scan, ScanRole::Map);
  const ScanRecord r =
      reg.addFrom(*pair.source_scan, s.initial, ScanRole::Track, /*search_attitude=*/true);
  return hasPose(r.status) ? reg.trajectory().back().pose : s.initial;
}

}  // namespace

const std::vector<Method>& methods() {
  static const std::vector<Method> table = {
      {"wl_p2plane_kdtree", "ours: point-to-plane, k-d tree target, Huber", wlPlaneKdTree},
      {"wl_p2plane_voxelmap", "ours: pipeline fine stage, VoxelMap target, Huber", wlPlaneVoxelMap},
      {"wl_p2point_kdtree", "ours: point-to-point, k-d tree target, no kernel", wlPointKdTree},
      {"wl_gicp_voxelmap", "ours: plane-to-plane (generalized ICP), VoxelMap target",
       wlGicpVoxelMap},
      {"wl_full_registration",
       "ours: Algorithm 1's per-scan registration (attitude search + coarse + fine)",
       wlFullRegistration},
  };
  return table;
}

}  // namespace wl::basin
