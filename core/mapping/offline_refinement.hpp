#pragma once
// Offline refinement of a registered trajectory, the accuracy step beyond the paper
// (docs/registration.md "Offline refinement"). Two methods:
//  - MapReRegistration (the default): every map scan registered again from its online
//    pose against a map of the other map scans (odd against even and back, map_passes
//    times), so no scan is aligned with itself;
//  - PoseGraph: nodes are the map scans' poses from the online pass; edges are pairwise
//    point-to-plane registrations between scans that see the same part of the structure
//    (the next scans in time, and loop closures: close in space, far apart in time), each
//    weighted by its own information matrix (registration_information.hpp), optimised
//    with node 0 fixed (the map frame).
// Tracking scans keep their pose relative to the map scan before them.
#include <nlohmann/json.hpp>
#include <vector>

#include "core/common/progress.hpp"
#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"
#include "core/io/scan_sequence.hpp"
#include "core/mapping/registration_params.hpp"

namespace wl {

enum class RefinementMethod { PoseGraph, MapReRegistration };

struct RefinementParams {
  RefinementMethod method = RefinementMethod::MapReRegistration;
  int map_passes = 3;  // MapReRegistration: passes over the scans
  // MapReRegistration: a Gaussian prior of this sigma on each scan's position around its
  // pose before the pass (0: none). Where the structure pins a direction the scan's points
  // move it; along one it leaves free (height under a deck seen at grazing angles, the
  // length of a row of pillars) the pose stays where the online pass put it.
  double map_prior_sigma_m = 0.03;
  int sequential_neighbours = 2;       // edges to the next this many map scans
  double loop_radius_m = 10.0;         // loop closure candidates: sensor positions this close ...
  double loop_min_separation_s = 8.0;  // ... and this far apart in time
  int loop_neighbours = 3;             // the closest this many candidates per scan
  double pair_correspondence_m = 0.5;  // bound of the pairwise ICP
  double min_overlap = 0.3;            // a pair whose scans overlap less is no edge
  double max_change_m = 1.5, max_change_deg = 8.0;  // pairwise result vs the online relative pose
};

struct RefinementResult {
  Trajectory trajectory;  // every pose of the input, refined
  PointCloud map;         // the merged sub-sampled map from the refined poses (map.ply)
  std::size_t nodes = 0, edges = 0, sequential_edges = 0, loop_edges = 0;
  std::size_t rejected_pairs = 0, outlier_edges = 0;
  int iterations = 0;
  double initial_cost = 0, final_cost = 0;
  double mean_change_m = 0, max_change_m = 0;  // refined vs online positions of map scans
  double wall_s = 0;
};
// The refinement stage's summary: refined (a pose graph of at least 3 nodes was solved),
// the graph's counts, its cost before and after, the position changes, compute_wall_s.
nlohmann::json toJson(const RefinementResult& r);

// trajectory[k] is the pose of scan seq[indices[k]]; in_map[k]: a map scan (a node).
RefinementResult refineTrajectory(const ScanSequence& seq, const Trajectory& trajectory,
                                  const std::vector<std::size_t>& indices,
                                  const std::vector<bool>& in_map, const RegistrationParams& rp,
                                  const RefinementParams& p, Progress& progress);

}  // namespace wl
