#include "core/pipeline/parameter_table.hpp"

#include <sstream>

#include "core/common/error.hpp"

namespace wl {
namespace {

using nlohmann::json;

ParamSpec row(std::string key, ParamType type, std::string unit, json def, double min,
              double max, double step, const char* stage, std::string group, std::string help,
              std::string flag = {}, std::vector<std::string> choices = {}) {
  ParamSpec s;
  s.key = std::move(key);
  s.type = type;
  s.unit = std::move(unit);
  s.default_value = std::move(def);
  s.min = min;
  s.max = max;
  s.step = step;
  s.stage = stage;
  s.group = std::move(group);
  s.help = std::move(help);
  s.cli_flag = std::move(flag);
  s.choices = std::move(choices);
  return s;
}

std::vector<ParamSpec> makeTable() {
  using T = ParamType;
  const char* reg = kStageRegistration;
  std::vector<ParamSpec> t;
  // --- Registration (seed paper Sec. 4.1-4.2, Algorithms 1 and 2) ---
  t.push_back(row("trajectory_file", T::String, "", "", 0, 0, 0, reg, "Registration",
                  "TUM file of the scans' poses in the map frame (t tx ty tz qx qy qz qw): "
                  "skips ICP and uses these poses for map, dense cloud, occupancy and mesh "
                  "(scans selected every dt_s as Algorithm 1; a scan without a pose within "
                  "1 ms is rejected as no_pose); empty = register with ICP",
                  "--trajectory"));
  t.push_back(row("cell_size_m", T::Double, "m", 0.18, 0.02, 5.0, 0.01, reg, "Registration",
                  "spatial resolution s: sub-sampling cell size of every used scan (Sec. 4.2)",
                  "--cell-size"));
  t.push_back(row("dt_s", T::Double, "s", 1.0, 0.0, 60.0, 0.1, reg, "Registration",
                  "temporal resolution: use one scan every dt seconds (0 = every scan)", "--dt"));
  t.push_back(row("icp_max_iterations", T::Int, "", 60, 1, 500, 1, reg, "Registration",
                  "ICP iteration cap per pass (Sec. 4.2: ensures termination in the required time)"));
  t.push_back(row("icp_metric", T::Choice, "", "plane_to_plane", 0, 0, 0, reg, "Registration",
                  "ICP error metric of the fine stage: plane-to-plane (generalized ICP: both "
                  "clouds' local planes; the default: on small views of hulls and platforms "
                  "point-to-plane walks 0.2-1 deg off the true pose), point-to-plane (decks and "
                  "walls let point-to-point slide), or Eq. (1) point-to-point as in the paper",
                  {}, {"point_to_point", "point_to_plane", "plane_to_plane"}));
  t.push_back(row("icp_kernel", T::Choice, "", "huber", 0, 0, 0, reg, "Registration",
                  "robust kernel on the ICP residuals (none = Eq. (1) exactly)", {},
                  {"none", "huber", "cauchy"}));
  t.push_back(row("icp_kernel_scale_m", T::Double, "m", 0.1, 0.001, 5.0, 0.01, reg,
                  "Registration", "scale of the robust kernel"));
  t.push_back(row("icp_convergence_m", T::Double, "m", 5e-4, 1e-7, 0.1, 1e-4, reg,
                  "Registration", "ICP stops when an iteration moves less than this ..."));
  t.push_back(row("icp_convergence_deg", T::Double, "deg", 5e-3, 1e-6, 1.0, 1e-3, reg,
                  "Registration", "... and rotates less than this"));
  t.push_back(row("max_speed_mps", T::Double, "m/s", 3.0, 0.05, 50.0, 0.1, reg, "Registration",
                  "max speed of the vehicle relative to the structure; correspondence bound = "
                  "max_speed_mps * dt_s + correspondence_margin_m (Sec. 4.2)"));
  t.push_back(row("max_accel_mps2", T::Double, "m/s^2", 1.5, 0.0, 100.0, 0.1, reg, "Registration",
                  "max change of that speed per second: with constant_velocity the prediction "
                  "error, hence the bound, is at most max_accel_mps2 * gap^2 (whichever is smaller)"));
  t.push_back(row("coarse_cell_m", T::Double, "m", 1.0, 0.0, 10.0, 0.1, reg, "Registration",
                  "coarse ICP stage on the scan re-sampled at this cell, against the map at "
                  "coarse_map_cell_m, with the bound halved from the wide one (0 = no coarse stage)"));
  t.push_back(row("coarse_map_cell_m", T::Double, "m", 0.5, 0.05, 10.0, 0.05, reg, "Registration",
                  "cell of the coarse stage's target: the merged map, one point per cell"));
  t.push_back(row("coarse_correspondence_m", T::Double, "m", 4.0, 0.0, 50.0, 0.5, reg,
                  "Registration",
                  "the coarse stage starts at the larger of this bound and the speed bound: it "
                  "must cover the rotation of the vehicle between used scans times their range"));
  t.push_back(row("coarse_iterations", T::Int, "", 10, 1, 200, 1, reg, "Registration",
                  "ICP iteration cap of each step of the coarse stage"));
  t.push_back(row("coarse_icp_metric", T::Choice, "", "point_to_plane", 0, 0, 0, reg,
                  "Registration",
                  "error metric of the coarse stage (point-to-plane converges in fewer "
                  "iterations from large rotations)",
                  {}, {"point_to_point", "point_to_plane"}));
  t.push_back(row("coarse_prior_sigma_m", T::Double, "m", 0.5, 0.0, 100.0, 0.1, reg,
                  "Registration",
                  "coarse stage: Gaussian prior of this sigma on the position the constant-"
                  "velocity model predicts; it decides the directions the structure leaves "
                  "free or periodic (pillar rows), 0 = off"));
  t.push_back(row("attitude_search_deg", T::Double, "deg", 15.0, 0.0, 45.0, 1.0, reg,
                  "Registration",
                  "before the coarse stage, score roll/pitch offsets up to this angle from the "
                  "prediction (waves roll the kayak by up to ~20 deg between scans 1 s apart); 0 = off"));
  t.push_back(row("attitude_search_yaw_deg", T::Double, "deg", 15.0, 0.0, 45.0, 1.0, reg,
                  "Registration",
                  "the attitude search's yaw offsets reach this angle (a kayak turning at a "
                  "structure's end at up to 35 deg/s changes its turn rate within a second)"));
  t.push_back(row("attitude_search_step_deg", T::Double, "deg", 5.0, 0.5, 45.0, 0.5, reg,
                  "Registration", "grid step of that search"));
  t.push_back(row("attitude_search_radius_m", T::Double, "m", 1.0, 0.05, 20.0, 0.1, reg,
                  "Registration", "distances in the search's score are truncated at this"));
  t.push_back(row("icp_point_fallback", T::Bool, "", true, 0, 0, 0, reg, "Registration",
                  "point-to-plane: matches on targets with no reliable plane (pillars, posts, "
                  "edges) add point-to-point rows instead of being left out, so a long deck and "
                  "wall do not leave the along-structure direction free"));
  t.push_back(row("bootstrap_s", T::Double, "s", 1.0, 0.0, 60.0, 0.1, reg, "Registration",
                  "every scan is registered for this long after the first used one, so the "
                  "constant-velocity prediction exists before the first dt step (without it the "
                  "first step's bound, max_speed * dt, reaches a jetty's pillar period); 0: off"));
  t.push_back(row("predict_rotation", T::Bool, "", false, 0, 0, 0, reg, "Registration",
                  "constant_velocity also extrapolates the last rotation (off: rolling seas "
                  "reverse the roll within seconds, so extrapolating it is worse than keeping it)"));
  t.push_back(row("correspondence_margin_m", T::Double, "m", 0.3, 0.0, 20.0, 0.05, reg,
                  "Registration",
                  "added to the speed bound: sensor noise plus rotation-induced displacement"));
  t.push_back(row("fine_correspondence_m", T::Double, "m", 0.5, 0.0, 20.0, 0.05, reg,
                  "Registration",
                  "second ICP pass with this tighter bound from the first result (0 = off)"));
  t.push_back(row("fine_hypothesis_m", T::Double, "m", 0.4, 0.0, 5.0, 0.05, reg, "Registration",
                  "the fine pass runs again from its result shifted by +- this along the "
                  "direction of travel and keeps the result with the most inliers (a jetty's "
                  "beams and pillars leave false minima ~0.36 m along the track); 0 = off"));
  t.push_back(row("constant_velocity", T::Bool, "", true, 0, 0, 0, reg, "Registration",
                  "initial guess = last pose + last motion (else the last pose, as Algorithm 1)"));
  t.push_back(row("min_range_m", T::Double, "m", 0.5, 0.0, 100.0, 0.1, reg, "Registration",
                  "LiDAR returns closer than this are ignored (own vehicle)"));
  t.push_back(row("max_scan_range_m", T::Double, "m", 120.0, 1.0, 1000.0, 1.0, reg,
                  "Registration", "LiDAR returns farther than this are ignored for registration"));
  t.push_back(row("min_points_per_scan", T::Int, "", 1000, 0, 10000000, 100, reg, "Rejection",
                  "scans with fewer returns are rejected as sky-looking (Sec. 6)"));
  t.push_back(row("max_residual_ratio", T::Double, "", 2.5, 0.0, 100.0, 0.1, reg, "Rejection",
                  "registrations whose fine-stage residual exceeds this many times the median "
                  "of the last 5 used scans' are rejected as high_residual, at most 5 in a row "
                  "(a wrong lock on a small view: 0.23 m against 0.05-0.1 m); 0 = off"));
  t.push_back(row("min_goodness", T::Double, "", 0.3, 0.0, 1.0, 0.05, reg, "Rejection",
                  "registrations whose ICP goodness (share of matched points) is lower are rejected"));
  t.push_back(row("min_overlap_share", T::Double, "", 0.4, 0.0, 1.0, 0.05, reg, "Rejection",
                  "registrations with less of the scan on the map (within 0.1 m) than this share of "
                  "the recent registrations' median are rejected as low_overlap (a lock on the wrong "
                  "place, or a structure that changed); 0 = off"));
  t.push_back(row("beyond_bound_overlap_gain", T::Double, "", 0.05, 0.0, 1.0, 0.01, reg, "Rejection",
                  "a registration moving farther from the prediction than the motion bound "
                  "(max_speed_mps / max_accel_mps2) is kept only when this much more of the scan "
                  "lies on the map than with the best fit within the bound; else it is rejected "
                  "as beyond_motion_bound (never clipped)"));
  t.push_back(row("max_jump_m", T::Double, "m", 4.0, 0.01, 100.0, 0.1, reg, "Rejection",
                  "registrations moving this far from the prediction are rejected as implausible"));
  t.push_back(row("max_rotation_deg", T::Double, "deg", 60.0, 0.1, 180.0, 1.0, reg, "Rejection",
                  "registrations rotating this far from the prediction are rejected"));
  t.push_back(row("map_voxel_m", T::Double, "m", 0.5, 0.02, 10.0, 0.05, reg, "Merged map",
                  "voxel size of the merged map used as registration target; also the "
                  "neighbourhood of its point-to-plane normals (1 m voxels spanning a pillar or "
                  "a deck edge bias the fine stage by ~0.15 deg against a map built from the "
                  "truth, 0.5 m by ~0.05 deg)"));
  t.push_back(row("map_points_per_voxel", T::Int, "", 30, 1, 1000, 1, reg, "Merged map",
                  "points kept per map voxel (bounds the merged map, KISS-ICP style; a 0.5 m "
                  "voxel of a plane holds ~8 points per scan at s = 0.18 m)"));
  t.push_back(row("map_radius_m", T::Double, "m", 100.0, 1.0, 10000.0, 5.0, reg, "Merged map",
                  "map voxels farther than this from the vehicle are dropped"));
  // --- Tracking and recovery ---
  t.push_back(row("adaptive_tracking", T::Bool, "", true, 0, 0, 0, reg, "Tracking",
                  "register scans between the dt grid's scans when the motion outruns one "
                  "registration (a fast turn, a failed or doubtful registration), down to the "
                  "sensor's rate; they carry a pose but do not enter the map"));
  t.push_back(row("tracking_rotation_budget", T::Double, "", 0.5, 0.05, 1.0, 0.05, reg, "Tracking",
                  "share of attitude_search_yaw_deg the rotation predicted until the next scan "
                  "may reach; a faster turn registers tracking scans in between"));
  t.push_back(row("relocalise_after_failures", T::Int, "", 5, 1, 1000, 1, reg, "Tracking",
                  "after this many consecutive failed scans at the sensor's rate, relocalise "
                  "globally against the map (FPFH features and sample consensus)"));
  t.push_back(row("segment_after_s", T::Double, "s", 3.0, 0.1, 3600.0, 0.5, reg, "Tracking",
                  "when relocalisation fails for this long, start a new segment in its own frame, "
                  "joined to the map once the structure is recognised again"));
  t.push_back(row("min_tracked_pct", T::Double, "%", 90.0, 0.0, 100.0, 1.0, kStageNone, "Tracking",
                  "below this share of the mission's time tracked, reconstruct warns and exits 4"));
  // --- Offline refinement (pose graph) ---
  const char* refine = kStageRefinement;
  t.push_back(row("refine_trajectory", T::Bool, "", true, 0, 0, 0, refine, "Refinement",
                  "offline and combined modes: refine the registered trajectory before the dense "
                  "cloud, the occupancy grid and the mesh are built (refine_method)"));
  t.push_back(row("refine_method", T::Choice, "", "map", 0, 0, 0, refine, "Refinement",
                  "map: each map scan registered again against the map of the other half of the "
                  "scans, 3 passes (the default); pose_graph: pairwise scan-to-scan registrations "
                  "with loop closures, optimised together (measured worse: single scans are "
                  "sparser targets than the map, docs/registration.md)",
                  {}, {"pose_graph", "map"}));
  t.push_back(row("refine_loop_radius_m", T::Double, "m", 10.0, 0.5, 200.0, 0.5, refine, "Refinement",
                  "loop closure candidates: map scans whose sensor positions are this close and "
                  "8 s or more apart in time"));
  t.push_back(row("refine_loop_neighbours", T::Int, "", 3, 0, 50, 1, refine, "Refinement",
                  "loop closures tried per map scan (the closest candidates)"));
  // --- Dense cloud (Algorithm 2, line 6-7) ---
  t.push_back(row("dense_max_range_m", T::Double, "m", 100.0, 1.0, 1000.0, 1.0, kStageDense,
                  "Dense cloud", "raw returns farther than this are left out of dense.ply"));
  // --- Occupancy (Algorithm 2 line 10, OctoMap) ---
  const char* occ = kStageOccupancy;
  t.push_back(row("voxel_m", T::Double, "m", 0.08, 0.01, 2.0, 0.01, occ, "Occupancy",
                  "OctoMap voxel size v (the paper used 8 cm)", "--voxel"));
  t.push_back(row("max_range_m", T::Double, "m", 60.0, 0.0, 1000.0, 1.0, occ, "Occupancy",
                  "rays longer than this are truncated (0 = unlimited)"));
  t.push_back(row("prob_hit", T::Double, "", 0.7, 0.5, 1.0, 0.01, occ, "Occupancy",
                  "OctoMap hit probability"));
  t.push_back(row("prob_miss", T::Double, "", 0.47, 0.0, 0.5, 0.01, occ, "Occupancy",
                  "OctoMap miss probability (OctoMap's default 0.4 erodes surfaces seen at "
                  "grazing angles, e.g. a deck's underside: 0.47 keeps a voxel occupied until "
                  "7 rays passed through it per ray that ended in it; docs/occupancy.md)"));
  t.push_back(row("clamp_min", T::Double, "", 0.1192, 0.0, 0.5, 0.01, occ, "Occupancy",
                  "OctoMap lower clamping probability"));
  t.push_back(row("clamp_max", T::Double, "", 0.971, 0.5, 1.0, 0.01, occ, "Occupancy",
                  "OctoMap upper clamping probability"));
  t.push_back(row("occupancy_threshold", T::Double, "", 0.5, 0.0, 1.0, 0.01,
                  kStageOccupancyExport, "Occupancy",
                  "occupied-probability threshold (high: clean, low: dense; Figs. 13-14)",
                  "--occupancy-threshold"));
  // --- Mesh ---
  const char* mesh = kStageMesh;
  t.push_back(row("mesher", T::Choice, "", "poisson", 0, 0, 0, mesh, "Mesh",
                  "surface reconstruction: ball pivoting, screened Poisson, or none", "--mesher",
                  {"bpa", "poisson", "none"}));
  t.push_back(row("mesh_input", T::Choice, "", "occupied_voxels", 0, 0, 0, mesh, "Mesh",
                  "mesher input: occupied voxel centres (paper) or the occupancy-filtered dense cloud",
                  {}, {"occupied_voxels", "filtered_dense"}));
  t.push_back(row("mesh_min_cluster_voxels", T::Int, "", 10, 0, 1000000, 1, mesh, "Mesh",
                  "occupied voxels in clusters of fewer voxels are left out of the mesher input "
                  "(sparse spurious returns, e.g. glints on the water); 0 = keep all"));
  t.push_back(row("mesh_cluster_reach_voxels", T::Int, "", 2, 1, 5, 1, mesh, "Mesh",
                  "two occupied voxels belong to one cluster when at most this many voxels apart "
                  "on every axis (1 = touching; 2-3 bridge the gaps of surfaces seen at grazing angles)"));
  t.push_back(row("normal_neighbours", T::Int, "", 16, 3, 200, 1, mesh, "Mesh",
                  "neighbours of the local PCA normal estimate"));
  t.push_back(row("bpa_radii_m", T::DoubleList, "m", json::array({0.1, 0.16, 0.24}), 0.001,
                  10.0, 0.01, mesh, "Mesh", "ball pivoting radii, smallest first"));
  t.push_back(row("poisson_depth", T::Int, "", 10, 4, 14, 1, mesh, "Mesh",
                  "screened Poisson octree depth"));
  t.push_back(row("poisson_point_weight", T::Double, "", 4.0, 0.0, 100.0, 0.5, mesh, "Mesh",
                  "screened Poisson point (interpolation) weight"));
  t.push_back(row("poisson_trim_distance_m", T::Double, "m", 0.0, 0.0, 10.0, 0.01, mesh, "Mesh",
                  "drop Poisson vertices farther than this from every mesher input point "
                  "(0 = automatic: the larger of 2 octree leaves and voxel_m)"));
  t.push_back(row("poisson_trim_quantile", T::Double, "", 0.05, 0.0, 0.5, 0.01, mesh, "Mesh",
                  "drop Poisson vertices in the lowest density quantile"));
  // --- Sonar (Sec. 4.3, Algorithm 3) ---
  const char* sonar = kStageSonar;
  t.push_back(row("sonar_to_lidar_translation_m", T::Vec3, "m", json::array({0.0, 0.0, 0.0}),
                  -100.0, 100.0, 0.01, sonar, "Sonar",
                  "sonar-to-LiDAR translation b (Eq. 5); default: the mission's value"));
  t.push_back(row("sonar_to_lidar_rpy_deg", T::Vec3, "deg", json::array({0.0, 0.0, 0.0}),
                  -360.0, 360.0, 0.1, sonar, "Sonar",
                  "sonar-to-LiDAR roll, pitch, yaw R (Eq. 5); default: the mission's value"));
  t.push_back(row("sonar_clusters", T::Int, "", 6, 1, 64, 1, sonar, "Sonar",
                  "background-filter clusters (Sec. 4.3: 6)"));
  // --- Execution ---
  t.push_back(row("threads", T::Int, "", 0, 0, 256, 1, kStageNone, "Execution",
                  "worker threads (0 = all cores); does not change results", "--threads"));
  return t;
}

}  // namespace

std::string ParamSpec::flag() const {
  if (!cli_flag.empty()) return cli_flag;
  std::string f = "--" + key;
  for (char& c : f)
    if (c == '_') c = '-';
  return f;
}

const std::vector<ParamSpec>& parameterTable() {
  static const std::vector<ParamSpec> table = makeTable();
  return table;
}

const ParamSpec* findParameterSpec(const std::string& key) {
  for (const auto& s : parameterTable())
    if (s.key == key) return &s;
  return nullptr;
}

const ParamSpec& parameterSpec(const std::string& key) {
  if (const ParamSpec* s = findParameterSpec(key)) return *s;
  throw UsageError("unknown parameter '" + key +
                   "' (waterline-cli reconstruct --help-params lists them)");
}

std::string paramTypeName(ParamType t) {
  switch (t) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "int";
    case ParamType::Double: return "double";
    case ParamType::Choice: return "choice";
    case ParamType::Vec3: return "vec3";
    case ParamType::DoubleList: return "list";
    case ParamType::String: return "string";
  }
  return "?";
}

std::string paramRangeText(const ParamSpec& s) {
  std::ostringstream o;
  if (s.type == ParamType::Choice) {
    for (std::size_t i = 0; i < s.choices.size(); ++i) o << (i ? "|" : "") << s.choices[i];
    return o.str();
  }
  if (s.type == ParamType::Bool) return "true|false";
  if (s.type == ParamType::String) return "text";
  o << "[" << s.min << ", " << s.max << "]";
  if (!s.unit.empty()) o << " " << s.unit;
  return o.str();
}

std::string parameterTableMarkdown() {
  std::ostringstream o;
  o << "| key | flag | type | unit | default | range | step | invalidates | help |\n"
    << "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : parameterTable()) {
    o << "| `" << s.key << "` | `" << s.flag() << "` | " << paramTypeName(s.type) << " | "
      << s.unit << " | `" << s.default_value.dump() << "` | " << paramRangeText(s) << " | ";
    if (s.step > 0) o << s.step;
    o << " | " << s.stage << " | " << s.help << " |\n";
  }
  return o.str();
}

}  // namespace wl
