#include "core/pipeline/registration_stage.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "core/common/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/json_file.hpp"
#include "core/io/ply.hpp"
#include "core/io/tum.hpp"
#include "core/mapping/dense_cloud.hpp"
#include "core/mapping/register_sequence.hpp"
#include "core/pipeline/choice_names.hpp"
#include "core/pipeline/given_trajectory.hpp"
#include "core/pipeline/sonar_stage.hpp"

namespace wl {
namespace {

using nlohmann::json;

// The median time between consecutive scans; 0 with fewer than two.
double medianScanPeriod(const ScanSequence& scans) {
  std::vector<double> d;
  for (std::size_t i = 1; i < scans.size(); ++i)
    d.push_back(scans.timestamp(i) - scans.timestamp(i - 1));
  if (d.empty()) return 0;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

std::string shortNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

void RegistrationStage::checkInput(const ScanSequence& scans, const ParameterSet& params) const {
  const double dt = params.getDouble("dt_s");
  const double period = medianScanPeriod(scans);
  // 0.9: scan times jitter around the period (capture frames by a few milliseconds), and a
  // dt equal to the nominal period is the common "every scan" choice.
  if (dt > 0 && period > 0 && dt < 0.9 * period) {
    const ParamSpec& s = parameterSpec("dt_s");
    throw UsageError("parameter dt_s (" + s.flag() + ") = " + shortNumber(dt) +
                     ": below the scan period of the input (" + shortNumber(period) +
                     " s, the median time between its " + std::to_string(scans.size()) +
                     " scans); allowed: 0 (every scan) or at least " + shortNumber(period) + " s");
  }
  const double voxel = params.getDouble("map_voxel_m");
  const double radius = params.getDouble("map_radius_m");
  if (voxel > radius) {
    const ParamSpec& s = parameterSpec("map_voxel_m");
    throw UsageError("parameter map_voxel_m (" + s.flag() + ") = " + shortNumber(voxel) +
                     ": larger than the map radius map_radius_m = " + shortNumber(radius) +
                     " m; allowed: at most map_radius_m");
  }
}

RegistrationParams registrationParamsFrom(const ParameterSet& p) {
  RegistrationParams r;
  r.cell_size_m = p.getDouble("cell_size_m");
  r.dt_s = p.getDouble("dt_s");
  // Scan filter.
  r.scan.min_range_m = p.getDouble("min_range_m");
  r.scan.max_scan_range_m = p.getDouble("max_scan_range_m");
  r.scan.min_points_per_scan = static_cast<std::size_t>(p.getInt("min_points_per_scan"));
  // Prediction and the motion bound.
  r.prediction.constant_velocity = p.getBool("constant_velocity");
  r.prediction.predict_rotation = p.getBool("predict_rotation");
  r.prediction.predict_heave = p.getBool("predict_heave");
  r.prediction.max_speed_mps = p.getDouble("max_speed_mps");
  r.prediction.max_accel_mps2 = p.getDouble("max_accel_mps2");
  r.prediction.correspondence_margin_m = p.getDouble("correspondence_margin_m");
  r.prediction.heave_span_s = p.getDouble("heave_span_s");
  // Attitude search.
  r.attitude.roll_pitch_deg = p.getDouble("attitude_search_deg");
  r.attitude.yaw_deg = p.getDouble("attitude_search_yaw_deg");
  r.attitude.step_deg = p.getDouble("attitude_search_step_deg");
  r.attitude.radius_m = p.getDouble("attitude_search_radius_m");
  // Coarse alignment.
  r.coarse.cell_m = p.getDouble("coarse_cell_m");
  r.coarse.map_cell_m = p.getDouble("coarse_map_cell_m");
  r.coarse.correspondence_m = p.getDouble("coarse_correspondence_m");
  r.coarse.iterations = p.getInt("coarse_iterations");
  r.coarse.metric = icpMetricFromName(p.getString("coarse_icp_metric"));
  r.coarse.prior_sigma_m = p.getDouble("coarse_prior_sigma_m");
  // Fine alignment.
  r.fine.icp.max_iterations = p.getInt("icp_max_iterations");
  r.fine.icp.metric = icpMetricFromName(p.getString("icp_metric"));
  r.fine.icp.kernel = robustKernelFromName(p.getString("icp_kernel"));
  r.fine.icp.kernel_scale_m = p.getDouble("icp_kernel_scale_m");
  r.fine.icp.convergence_translation_m = p.getDouble("icp_convergence_m");
  r.fine.icp.convergence_rotation_deg = p.getDouble("icp_convergence_deg");
  r.fine.icp.point_fallback = p.getBool("icp_point_fallback");
  r.fine.correspondence_m = p.getDouble("fine_correspondence_m");
  r.fine.hypothesis_m = p.getDouble("fine_hypothesis_m");
  r.fine.prior_share = p.getDouble("fine_prior_share");
  // Rejection.
  r.rejection.min_goodness = p.getDouble("min_goodness");
  r.rejection.min_overlap_share = p.getDouble("min_overlap_share");
  r.rejection.max_residual_ratio = p.getDouble("max_residual_ratio");
  r.rejection.max_jump_m = p.getDouble("max_jump_m");
  r.rejection.max_rotation_deg = p.getDouble("max_rotation_deg");
  r.rejection.beyond_bound_overlap_gain = p.getDouble("beyond_bound_overlap_gain");
  // Map.
  r.map.voxel_m = p.getDouble("map_voxel_m");
  r.map.points_per_voxel = p.getInt("map_points_per_voxel");
  r.map.radius_m = p.getDouble("map_radius_m");
  // Tracking and recovery.
  r.tracking.bootstrap_s = p.getDouble("bootstrap_s");
  r.tracking.adaptive = p.getBool("adaptive_tracking");
  r.tracking.rotation_budget_share = p.getDouble("tracking_rotation_budget");
  r.tracking.min_tracked_pct = p.getDouble("min_tracked_pct");
  r.recovery.failures_before_relocalise = p.getInt("relocalise_after_failures");
  r.recovery.segment_after_s = p.getDouble("segment_after_s");
  if (r.scan.min_range_m >= r.scan.max_scan_range_m)
    throw UsageError("parameter min_range_m (" + std::to_string(r.scan.min_range_m) +
                     ") must be smaller than max_scan_range_m (" +
                     std::to_string(r.scan.max_scan_range_m) + ")");
  return r;
}

RegistrationFiles loadRegistrationFiles(const std::filesystem::path& dir) {
  RegistrationFiles f;
  f.trajectory = readTum(dir / "trajectory.tum");
  const json j = readJsonFile(dir / "registration.json");
  try {
    f.used_indices = j.at("used_indices").get<std::vector<std::size_t>>();
    f.scans_available = j.at("scans_available").get<std::size_t>();
    for (const auto& s : j.at("scans_detail")) f.scans.push_back(scanRecordFromJson(s));
  } catch (const json::exception& e) {
    throw InputError(dir / "registration.json", std::string("unexpected content: ") + e.what());
  }
  if (f.used_indices.size() != f.trajectory.size())
    throw InputError(dir / "registration.json", "used_indices and trajectory.tum differ in length");
  if (j.contains("recovery")) f.recovery = recoveryCountsFromJson(j["recovery"]);
  std::map<std::size_t, ScanStatus> status;
  for (const auto& r : f.scans) status[r.index] = r.status;
  for (std::size_t k = 0; k < f.trajectory.size(); ++k) {
    const auto it = status.find(f.used_indices[k]);
    if (it != status.end() && it->second == ScanStatus::Tracked) continue;
    f.map_trajectory.push_back(f.trajectory[k]);
    f.map_indices.push_back(f.used_indices[k]);
  }
  return f;
}

std::string RegistrationStage::externalInputKey(const ParameterSet& params) const {
  const std::string file = params.getString("trajectory_file");
  return file.empty() ? std::string() : trajectoryFileFingerprint(file);
}

json RegistrationStage::run(StageContext& ctx) {
  const RegistrationParams rp = registrationParamsFrom(ctx.params);
  const std::string given = ctx.params.getString("trajectory_file");
  SequenceRegistration reg = given.empty()
                                 ? registerSequence(ctx.scans, rp, ctx.progress)
                                 : registerFromTrajectory(ctx.scans, given, rp, ctx.progress);
  if (reg.trajectory.empty())
    throw Error("registration failed: no scan of " + ctx.scans.root().string() +
                " has at least min_points_per_scan = " +
                std::to_string(rp.scan.min_points_per_scan) + " returns");
  writeTum(ctx.dir / "trajectory.tum", reg.trajectory);
  writePlyCloud(ctx.dir / "map.ply", reg.map);
  json detail = json::array();
  for (const auto& r : reg.scans) detail.push_back(toJson(r));
  const json recovery = toJson(reg.recovery);
  writeJsonFile(ctx.dir / "registration.json", {{"scans_available", reg.scans_available},
                                                {"used_indices", reg.used_indices},
                                                {"recovery", recovery},
                                                {"scans_detail", detail}});
  return {{"trajectory_source", given.empty() ? std::string("icp") : given},
          {"trajectory_poses", reg.trajectory.size()},
          {"map_points", reg.map.size()},
          {"path_length_m", pathLength(reg.trajectory)},
          {"compute_wall_s", reg.wall_s},
          {"scans", scanSummaryJson(reg.scans, reg.scans_available)},
          {"recovery", recovery},
          {"icp", icpSummaryJson(reg.scans)}};
}

json DenseStage::run(StageContext& ctx) {
  const RegistrationFiles reg = loadRegistrationFiles(ctx.upstream(kStageRefinement).dir);
  // Combined mode: the sonar stage's points follow the LiDAR's, source 1, scan = ping.
  SonarPoints sonar;
  if (ctx.mode == ReconstructMode::Combined) sonar = loadSonarPoints(ctx.upstream(kStageSonar).dir);
  const DenseCloudResult d =
      writeDenseCloud(ctx.scans, reg.map_trajectory, reg.map_indices, ctx.dir / "dense.ply",
                      ctx.params.getDouble("dense_max_range_m"), ctx.progress,
                      sonar.cloud.empty() ? nullptr : &sonar);
  return toJson(d);
}

}  // namespace wl
