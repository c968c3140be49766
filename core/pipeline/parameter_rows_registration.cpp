// The parameter table's registration rows (seed paper Sec. 4.1-4.2, Algorithms 1 and 2),
// in the order the GUI lists them; the table itself is parameter_table.cpp.
#include "core/mapping/registration_params.hpp"
#include "core/pipeline/choice_names.hpp"
#include "core/pipeline/parameter_rows.hpp"

namespace wl::parameter_rows {

using nlohmann::json;

// Rows laid out by hand, several named fields to a line (clang-format would give each its own).
// A row leaves out the fields it does not need: GCC's -Wextra would warn for each of them.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
// clang-format off
namespace {

// Registration: the input and the map sampling (Algorithm 1 lines 1-3).
void addRegistrationSequenceRows(std::vector<ParamSpec>& t) {
  using T = ParamType;
  const RegistrationParams R;
  const char* reg = kStageRegistration;
  t.push_back({.key = "trajectory_file", .label = "Given trajectory file",
               .type = T::String, .default_value = "", .stage = reg,
               .group = "Registration",
               .help = "TUM file of the scans' poses in the map frame (t tx ty tz qx qy qz qw): "
                       "skips ICP and uses these poses for map, dense cloud, occupancy and mesh "
                       "(scans selected every dt_s as Algorithm 1; a scan without a pose within 1 "
                       "ms is rejected as no_pose); empty = register with ICP",
               .aliases = {"--trajectory"}});
  t.push_back({.key = "cell_size_m", .label = "Cell size",
               .type = T::Double, .unit = "m", .default_value = R.cell_size_m,
               .min = 0.02, .max = 5.0, .step = 0.01, .stage = reg, .group = "Registration",
               .advanced = false,
               .help = "spatial resolution s: sub-sampling cell size of every used scan (Sec. 4.2)",
               .aliases = {"--cell-size"}});
  t.push_back({.key = "dt_s", .label = "Scan interval Δt",
               .type = T::Double, .unit = "s", .default_value = R.dt_s, .min = 0.0,
               .max = 60.0, .step = 0.1, .stage = reg, .group = "Registration", .advanced = false,
               .help = "temporal resolution: use one scan every dt seconds (0 = every scan)",
               .aliases = {"--dt"}});
}

// Registration: the ICP of the fine stage.
void addRegistrationIcpRows(std::vector<ParamSpec>& t) {
  using T = ParamType;
  const RegistrationParams R;
  const char* reg = kStageRegistration;
  t.push_back({.key = "icp_max_iterations", .label = "ICP iterations", .type = T::Int,
               .default_value = R.fine.icp.max_iterations, .min = 1, .max = 500, .step = 1,
               .stage = reg, .group = "Registration",
               .help = "ICP iteration cap per pass (Sec. 4.2: ensures termination in the "
                       "required time)"});
  t.push_back({.key = "icp_metric", .label = "ICP metric", .type = T::Choice,
               .default_value = icpMetricName(R.fine.icp.metric),
               .choices = {"point_to_point", "point_to_plane", "plane_to_plane"}, .stage = reg,
               .group = "Registration",
               .help = "ICP error metric of the fine stage: plane-to-plane (generalized ICP: "
                       "both clouds' local planes; the default: on small views of hulls and "
                       "platforms point-to-plane walks 0.2-1 deg off the true pose), "
                       "point-to-plane (decks and walls let point-to-point slide), or Eq. (1) "
                       "point-to-point as in the paper"});
  t.push_back({.key = "icp_kernel", .label = "Robust kernel", .type = T::Choice,
               .default_value = robustKernelName(R.fine.icp.kernel),
               .choices = {"none", "huber", "cauchy"}, .stage = reg, .group = "Registration",
               .help = "robust kernel on the ICP residuals (none = Eq. (1) exactly)"});
  t.push_back({.key = "icp_kernel_scale_m", .label = "Robust kernel scale",
               .type = T::Double, .unit = "m",
               .default_value = R.fine.icp.kernel_scale_m, .min = 0.001, .max = 5.0, .step = 0.01,
               .stage = reg, .group = "Registration", .help = "scale of the robust kernel"});
  t.push_back({.key = "icp_convergence_m", .label = "Convergence: translation",
               .type = T::Double, .unit = "m",
               .default_value = R.fine.icp.convergence_translation_m, .min = 1e-7, .max = 0.1,
               .step = 1e-4, .stage = reg, .group = "Registration",
               .help = "ICP stops when an iteration moves less than this ..."});
  t.push_back({.key = "icp_convergence_deg", .label = "Convergence: rotation",
               .type = T::Double, .unit = "deg",
               .default_value = R.fine.icp.convergence_rotation_deg, .min = 1e-6, .max = 1.0,
               .step = 1e-3, .stage = reg, .group = "Registration",
               .help = "... and rotates less than this"});
}

// Registration: the motion bound (Sec. 4.2).
void addRegistrationMotionBoundRows(std::vector<ParamSpec>& t) {
  using T = ParamType;
  const RegistrationParams R;
  const char* reg = kStageRegistration;
  t.push_back({.key = "max_speed_mps", .label = "Maximum speed", .type = T::Double, .unit = "m/s",
               .default_value = R.prediction.max_speed_mps, .min = 0.05, .max = 50.0, .step = 0.1,
               .stage = reg, .group = "Registration", .advanced = false,
               .help = "max speed of the vehicle relative to the structure; correspondence "
                       "bound = max_speed_mps * dt_s + correspondence_margin_m (Sec. 4.2)"});
  t.push_back({.key = "max_accel_mps2", .label = "Maximum acceleration",
               .type = T::Double, .unit = "m/s^2",
               .default_value = R.prediction.max_accel_mps2, .min = 0.0, .max = 100.0, .step = 0.1,
               .stage = reg, .group = "Registration",
               .help = "max change of that speed per second: with constant_velocity the "
                       "prediction error, hence the bound, is at most max_accel_mps2 * gap^2 "
                       "(whichever is smaller)"});
}

// Registration: the coarse stage.
void addRegistrationCoarseRows(std::vector<ParamSpec>& t) {
  using T = ParamType;
  const RegistrationParams R;
  const char* reg = kStageRegistration;
  t.push_back({.key = "coarse_cell_m", .label = "Coarse cell size", .type = T::Double, .unit = "m",
               .default_value = R.coarse.cell_m, .min = 0.0, .max = 10.0, .step = 0.1, .stage = reg,
               .group = "Registration",
               .help = "coarse ICP stage on the scan re-sampled at this cell, against the map "
                       "at coarse_map_cell_m, with the bound halved from the wide one (0 = no "
                       "coarse stage)"});
  t.push_back({.key = "coarse_map_cell_m", .label = "Coarse map cell size",
               .type = T::Double, .unit = "m",
               .default_value = R.coarse.map_cell_m, .min = 0.05, .max = 10.0, .step = 0.05,
               .stage = reg, .group = "Registration",
               .help = "cell of the coarse stage's target: the merged map, one point per cell"});
  t.push_back({.key = "coarse_correspondence_m", .label = "Coarse correspondence distance",
               .type = T::Double, .unit = "m",
               .default_value = R.coarse.correspondence_m, .min = 0.0, .max = 50.0, .step = 0.5,
               .stage = reg, .group = "Registration",
               .help = "the coarse stage starts at the larger of this bound and the speed "
                       "bound: it must cover the rotation of the vehicle between used scans "
                       "times their range"});
  t.push_back({.key = "coarse_iterations", .label = "Coarse iterations",
               .type = T::Int, .default_value = R.coarse.iterations,
               .min = 1, .max = 200, .step = 1, .stage = reg, .group = "Registration",
               .help = "ICP iteration cap of each step of the coarse stage"});
  t.push_back({.key = "coarse_icp_metric", .label = "Coarse ICP metric", .type = T::Choice,
               .default_value = icpMetricName(R.coarse.metric),
               .choices = {"point_to_point", "point_to_plane"}, .stage = reg,
               .group = "Registration",
               .help = "error metric of the coarse stage (point-to-plane converges in fewer "
                       "iterations from large rotations)"});
  t.push_back({.key = "coarse_prior_sigma_m", .label = "Coarse position prior σ",
               .type = T::Double, .unit = "m",
               .default_value = R.coarse.prior_sigma_m, .min = 0.0, .max = 100.0, .step = 0.1,
               .stage = reg, .group = "Registration",
               .help = "coarse stage: Gaussian prior of this sigma on the position the "
                       "constant-velocity model predicts; it decides the directions the "
                       "structure leaves free or periodic (pillar rows), 0 = off"});
}

// Registration: the attitude search.
void addRegistrationAttitudeRows(std::vector<ParamSpec>& t) {
  using T = ParamType;
  const RegistrationParams R;
  const char* reg = kStageRegistration;
  t.push_back({.key = "attitude_search_deg", .label = "Attitude search: roll and pitch",
               .type = T::Double, .unit = "deg",
               .default_value = R.attitude.roll_pitch_deg, .min = 0.0, .max = 45.0, .step = 1.0,
               .stage = reg, .group = "Registration",
               .help = "before the coarse stage, score roll/pitch offsets up to this angle from "
                       "the prediction (waves roll the kayak by up to ~20 deg between scans 1 s "
                       "apart); 0 = off"});
  t.push_back({.key = "attitude_search_yaw_deg", .label = "Attitude search: yaw",
               .type = T::Double, .unit = "deg",
               .default_value = R.attitude.yaw_deg, .min = 0.0, .max = 45.0, .step = 1.0,
               .stage = reg, .group = "Registration",
               .help = "the attitude search's yaw offsets reach this angle (a kayak turning at "
                       "a structure's end at up to 35 deg/s changes its turn rate within a "
                       "second)"});
  t.push_back({.key = "attitude_search_step_deg", .label = "Attitude search: step",
               .type = T::Double, .unit = "deg",
               .default_value = R.attitude.step_deg, .min = 0.5, .max = 45.0, .step = 0.5,
               .stage = reg, .group = "Registration", .help = "grid step of that search"});
  t.push_back({.key = "attitude_search_radius_m", .label = "Attitude search: radius",
               .type = T::Double, .unit = "m",
               .default_value = R.attitude.radius_m, .min = 0.05, .max = 20.0, .step = 0.1,
               .stage = reg, .group = "Registration",
               .help = "distances in the search's score are truncated at this"});
}

// Registration: the prediction, the bootstrap and the fine stage.
void addRegistrationPredictionAndFineRows(std::vector<ParamSpec>& t) {
  using T = ParamType;
  const RegistrationParams R;
  const char* reg = kStageRegistration;
  t.push_back({.key = "icp_point_fallback", .label = "Point-to-point fallback", .type = T::Bool,
               .default_value = R.fine.icp.point_fallback, .stage = reg, .group = "Registration",
               .help = "point-to-plane: matches on targets with no reliable plane (pillars, "
                       "posts, edges) add point-to-point rows instead of being left out, so a "
                       "long deck and wall do not leave the along-structure direction free"});
  t.push_back({.key = "bootstrap_s", .label = "Bootstrap period", .type = T::Double, .unit = "s",
               .default_value = R.tracking.bootstrap_s, .min = 0.0, .max = 60.0, .step = 0.1,
               .stage = reg, .group = "Registration",
               .help = "every scan is registered for this long after the first used one, so the "
                       "constant-velocity prediction exists before the first dt step (without "
                       "it the first step's bound, max_speed * dt, reaches a jetty's pillar "
                       "period); 0 = off"});
  t.push_back({.key = "predict_rotation", .label = "Predict rotation", .type = T::Bool,
               .default_value = R.prediction.predict_rotation, .stage = reg,
               .group = "Registration",
               .help = "constant_velocity also extrapolates the last rotation (off: rolling "
                       "seas reverse the roll within seconds, so extrapolating it is worse than "
                       "keeping it)"});
  t.push_back({.key = "predict_heave", .label = "Predict heave", .type = T::Bool,
               .default_value = R.prediction.predict_heave, .stage = reg,
               .group = "Registration",
               .help = "constant_velocity also extrapolates the motion along the map's z (off "
                       "keeps the last height: better on the floating platform, worse on three "
                       "of 60 jetty missions; docs/registration.md, Prediction)"});
  t.push_back({.key = "heave_span_s", .label = "Heave span", .type = T::Double, .unit = "s",
               .default_value = R.prediction.heave_span_s, .min = 0.0, .max = 10.0,
               .step = 0.1, .stage = reg, .group = "Registration",
               .help = "predict_heave extrapolates the height from the motion over at least "
                       "this span and keeps it until the poses span that long (the rest of the "
                       "motion: over half the gap); between poses 0.1 s apart the height change "
                       "is mostly their errors (0 = half the gap; docs/registration.md, "
                       "Prediction)"});
  t.push_back({.key = "correspondence_margin_m", .label = "Correspondence margin",
               .type = T::Double, .unit = "m",
               .default_value = R.prediction.correspondence_margin_m, .min = 0.0, .max = 20.0,
               .step = 0.05, .stage = reg, .group = "Registration",
               .help = "added to the speed bound: sensor noise plus rotation-induced "
                       "displacement"});
  t.push_back({.key = "fine_correspondence_m", .label = "Fine correspondence distance",
               .type = T::Double, .unit = "m",
               .default_value = R.fine.correspondence_m, .min = 0.0, .max = 20.0, .step = 0.05,
               .stage = reg, .group = "Registration",
               .help = "second ICP pass with this tighter bound from the first result (0 = off)"});
  t.push_back({.key = "fine_hypothesis_m", .label = "Fine along-track hypothesis",
               .type = T::Double, .unit = "m",
               .default_value = R.fine.hypothesis_m, .min = 0.0, .max = 5.0, .step = 0.05,
               .stage = reg, .group = "Registration",
               .help = "the fine pass runs again from its result shifted by +- this along the "
                       "direction of travel and keeps the result with the most inliers (a "
                       "jetty's beams and pillars leave false minima ~0.36 m along the track); "
                       "0 = off"});
  t.push_back({.key = "fine_prior_share", .label = "Fine position prior share", .type = T::Double,
               .default_value = R.fine.prior_share, .min = 0.0, .max = 1.0, .step = 0.001,
               .stage = reg, .group = "Registration",
               .help = "the fine pass holds the predicted position along a direction the "
                       "view constrains less than this share of its best one (a prior of "
                       "that weight; 0 = off)"});
  t.push_back({.key = "constant_velocity", .label = "Constant-velocity guess", .type = T::Bool,
               .default_value = R.prediction.constant_velocity, .stage = reg,
               .group = "Registration",
               .help = "initial guess = last pose + last motion (else the last pose, as "
                       "Algorithm 1)"});
}

// Registration: the scan filter.
void addRegistrationScanFilterRows(std::vector<ParamSpec>& t) {
  using T = ParamType;
  const RegistrationParams R;
  const char* reg = kStageRegistration;
  t.push_back({.key = "min_range_m", .label = "LiDAR minimum range", .type = T::Double, .unit = "m",
               .default_value = R.scan.min_range_m, .min = 0.0, .max = 100.0, .step = 0.1,
               .stage = reg, .group = "Registration",
               .help = "LiDAR returns closer than this are ignored (own vehicle)"});
  t.push_back({.key = "max_scan_range_m", .label = "LiDAR maximum range",
               .type = T::Double, .unit = "m",
               .default_value = R.scan.max_scan_range_m, .min = 1.0, .max = 1000.0, .step = 1.0,
               .stage = reg, .group = "Registration",
               .help = "LiDAR returns farther than this are ignored for registration"});
  t.push_back({.key = "min_points_per_scan", .label = "Minimum points per scan", .type = T::Int,
               .default_value = R.scan.min_points_per_scan, .min = 0, .max = 10000000, .step = 100,
               .stage = reg, .group = "Rejection",
               .help = "scans with fewer returns are rejected as sky-looking (Sec. 6)"});
}

// Registration: the rejection policy.
void addRegistrationRejectionRows(std::vector<ParamSpec>& t) {
  using T = ParamType;
  const RegistrationParams R;
  const char* reg = kStageRegistration;
  t.push_back({.key = "max_residual_ratio", .label = "Maximum residual ratio", .type = T::Double,
               .default_value = R.rejection.max_residual_ratio, .min = 0.0, .max = 100.0,
               .step = 0.1, .stage = reg, .group = "Rejection",
               .help = "registrations whose fine-stage residual exceeds this many times the "
                       "median of the last 5 used scans' are rejected as high_residual, at most "
                       "5 in a row (a wrong lock on a small view: 0.23 m against 0.05-0.1 m); 0 "
                       "= off"});
  t.push_back({.key = "min_goodness", .label = "Minimum goodness",
               .type = T::Double, .default_value = R.rejection.min_goodness,
               .min = 0.0, .max = 1.0, .step = 0.05, .stage = reg, .group = "Rejection",
               .help = "registrations whose ICP goodness (share of matched points) is lower are "
                       "rejected"});
  t.push_back({.key = "min_overlap_share", .label = "Minimum overlap share", .type = T::Double,
               .default_value = R.rejection.min_overlap_share, .min = 0.0, .max = 1.0, .step = 0.05,
               .stage = reg, .group = "Rejection",
               .help = "registrations with less of the scan on the map (within 0.1 m) than this "
                       "share of the recent registrations' median are rejected as low_overlap "
                       "(a lock on the wrong place, or a structure that changed); 0 = off"});
  t.push_back({.key = "beyond_bound_overlap_gain", .label = "Beyond-bound overlap gain",
               .type = T::Double,
               .default_value = R.rejection.beyond_bound_overlap_gain, .min = 0.0, .max = 1.0,
               .step = 0.01, .stage = reg, .group = "Rejection",
               .help = "a registration moving farther from the prediction than the motion bound "
                       "(max_speed_mps / max_accel_mps2) is kept only when this much more of "
                       "the scan lies on the map than with the best fit within the bound; else "
                       "it is rejected as beyond_motion_bound (never clipped)"});
  t.push_back({.key = "max_jump_m", .label = "Maximum jump", .type = T::Double, .unit = "m",
               .default_value = R.rejection.max_jump_m, .min = 0.01, .max = 100.0, .step = 0.1,
               .stage = reg, .group = "Rejection",
               .help = "registrations moving this far from the prediction are rejected as "
                       "implausible"});
  t.push_back({.key = "max_rotation_deg", .label = "Maximum rotation",
               .type = T::Double, .unit = "deg",
               .default_value = R.rejection.max_rotation_deg, .min = 0.1, .max = 180.0, .step = 1.0,
               .stage = reg, .group = "Rejection",
               .help = "registrations rotating this far from the prediction are rejected"});
}

// Registration: the merged map.
void addRegistrationMapRows(std::vector<ParamSpec>& t) {
  using T = ParamType;
  const RegistrationParams R;
  const char* reg = kStageRegistration;
  t.push_back({.key = "map_voxel_m", .label = "Map voxel size",
               .type = T::Double, .unit = "m", .default_value = R.map.voxel_m,
               .min = 0.02, .max = 10.0, .step = 0.05, .stage = reg, .group = "Merged map",
               .help = "voxel size of the merged map used as registration target; also the "
                       "neighbourhood of its point-to-plane normals (1 m voxels spanning a "
                       "pillar or a deck edge bias the fine stage by ~0.15 deg against a map "
                       "built from the truth, 0.5 m by ~0.05 deg)"});
  t.push_back({.key = "map_points_per_voxel", .label = "Points per map voxel", .type = T::Int,
               .default_value = R.map.points_per_voxel, .min = 1, .max = 1000, .step = 1,
               .stage = reg, .group = "Merged map",
               .help = "points kept per map voxel (bounds the merged map, KISS-ICP style; a 0.5 "
                       "m voxel of a plane holds ~8 points per scan at s = 0.18 m)"});
  t.push_back({.key = "map_radius_m", .label = "Map radius", .type = T::Double, .unit = "m",
               .default_value = R.map.radius_m, .min = 1.0, .max = 10000.0, .step = 5.0,
               .stage = reg, .group = "Merged map",
               .help = "map voxels farther than this from the vehicle are dropped"});
}

}  // namespace

// Registration (seed paper Sec. 4.1-4.2, Algorithms 1 and 2), in the order the GUI lists them.
void addRegistrationRows(std::vector<ParamSpec>& t) {
  addRegistrationSequenceRows(t);
  addRegistrationIcpRows(t);
  addRegistrationMotionBoundRows(t);
  addRegistrationCoarseRows(t);
  addRegistrationAttitudeRows(t);
  addRegistrationPredictionAndFineRows(t);
  addRegistrationScanFilterRows(t);
  addRegistrationRejectionRows(t);
  addRegistrationMapRows(t);
}
// clang-format on
#pragma GCC diagnostic pop

}  // namespace wl::parameter_rows
