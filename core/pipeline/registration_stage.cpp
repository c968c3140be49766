#include "core/pipeline/registration_stage.hpp"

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
#include "core/pipeline/given_trajectory.hpp"

namespace wl {
namespace {

using nlohmann::json;

IcpMetric metricFrom(const std::string& s) {
  return s == "point_to_plane" ? IcpMetric::PointToPlane : IcpMetric::PointToPoint;
}
RobustKernel kernelFrom(const std::string& s) {
  if (s == "huber") return RobustKernel::Huber;
  if (s == "cauchy") return RobustKernel::Cauchy;
  return RobustKernel::None;
}

}  // namespace

RegistrationParams registrationParamsFrom(const ParameterSet& p) {
  RegistrationParams r;
  r.cell_size_m = p.getDouble("cell_size_m");
  r.dt_s = p.getDouble("dt_s");
  r.icp.max_iterations = p.getInt("icp_max_iterations");
  r.icp.metric = metricFrom(p.getString("icp_metric"));
  r.icp.kernel = kernelFrom(p.getString("icp_kernel"));
  r.icp.kernel_scale_m = p.getDouble("icp_kernel_scale_m");
  r.icp.convergence_translation_m = p.getDouble("icp_convergence_m");
  r.icp.convergence_rotation_deg = p.getDouble("icp_convergence_deg");
  r.max_speed_mps = p.getDouble("max_speed_mps");
  r.max_accel_mps2 = p.getDouble("max_accel_mps2");
  r.coarse_cell_m = p.getDouble("coarse_cell_m");
  r.coarse_map_cell_m = p.getDouble("coarse_map_cell_m");
  r.coarse_correspondence_m = p.getDouble("coarse_correspondence_m");
  r.coarse_iterations = p.getInt("coarse_iterations");
  r.coarse_metric = metricFrom(p.getString("coarse_icp_metric"));
  r.predict_rotation = p.getBool("predict_rotation");
  r.bootstrap_s = p.getDouble("bootstrap_s");
  r.coarse_prior_sigma_m = p.getDouble("coarse_prior_sigma_m");
  r.icp.point_fallback = p.getBool("icp_point_fallback");
  r.attitude_search_deg = p.getDouble("attitude_search_deg");
  r.attitude_search_step_deg = p.getDouble("attitude_search_step_deg");
  r.attitude_search_yaw_deg = p.getDouble("attitude_search_yaw_deg");
  r.attitude_search_radius_m = p.getDouble("attitude_search_radius_m");
  r.correspondence_margin_m = p.getDouble("correspondence_margin_m");
  r.fine_correspondence_m = p.getDouble("fine_correspondence_m");
  r.fine_hypothesis_m = p.getDouble("fine_hypothesis_m");
  r.constant_velocity = p.getBool("constant_velocity");
  r.min_range_m = p.getDouble("min_range_m");
  r.max_range_m = p.getDouble("max_scan_range_m");
  r.min_points_per_scan = static_cast<std::size_t>(p.getInt("min_points_per_scan"));
  r.min_goodness = p.getDouble("min_goodness");
  r.max_residual_ratio = p.getDouble("max_residual_ratio");
  r.max_jump_m = p.getDouble("max_jump_m");
  r.max_rotation_deg = p.getDouble("max_rotation_deg");
  r.map_voxel_m = p.getDouble("map_voxel_m");
  r.map_points_per_voxel = p.getInt("map_points_per_voxel");
  r.map_radius_m = p.getDouble("map_radius_m");
  if (r.min_range_m >= r.max_range_m)
    throw UsageError("parameter min_range_m (" + std::to_string(r.min_range_m) +
                     ") must be smaller than max_scan_range_m (" + std::to_string(r.max_range_m) + ")");
  return r;
}

json scanSummaryJson(const std::vector<ScanRecord>& scans, std::size_t available) {
  std::map<std::string, int> reasons;
  int used = 0;
  for (const auto& r : scans) {
    if (r.status == ScanStatus::Used) ++used;
    else ++reasons[scanStatusName(r.status)];
  }
  json by_reason = json::object();
  for (const char* n : {"too_few_points", "not_converged", "low_goodness", "implausible_jump", "no_pose",
                        "high_residual"})
    by_reason[n] = reasons[n];
  return {{"available", available},
          {"read", scans.size()},
          {"used", used},
          {"rejected", static_cast<int>(scans.size()) - used},
          {"rejected_by_reason", by_reason}};
}

json icpSummaryJson(const std::vector<ScanRecord>& scans) {
  double g = 0, it = 0, res = 0, conv = 0;
  int n = 0;
  for (const auto& r : scans) {
    if (!r.registered) continue;
    g += r.goodness;
    it += r.iterations;
    res += r.residual_m;
    conv += r.converged ? 1 : 0;
    ++n;
  }
  const double d = n ? n : 1;
  return {{"registrations", n},
          {"goodness_mean", g / d},
          {"iterations_mean", it / d},
          {"residual_mean_m", res / d},
          {"converged_share", conv / d}};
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
  return f;
}

std::string RegistrationStage::externalInputKey(const ParameterSet& params) const {
  const std::string file = params.getString("trajectory_file");
  return file.empty() ? std::string() : trajectoryFileFingerprint(file);
}

json RegistrationStage::run(StageContext& ctx) {
  const RegistrationParams rp = registrationParamsFrom(ctx.params);
  const std::string given = ctx.params.getString("trajectory_file");
  SequenceRegistration reg = given.empty() ? registerSequence(ctx.scans, rp, ctx.progress)
                                           : registerFromTrajectory(ctx.scans, given, rp, ctx.progress);
  if (reg.trajectory.empty())
    throw Error("registration failed: no scan of " + ctx.scans.root().string() +
                " has at least min_points_per_scan = " + std::to_string(rp.min_points_per_scan) +
                " returns");
  writeTum(ctx.dir / "trajectory.tum", reg.trajectory);
  writePlyCloud(ctx.dir / "map.ply", reg.map);
  json detail = json::array();
  for (const auto& r : reg.scans) detail.push_back(toJson(r));
  writeJsonFile(ctx.dir / "registration.json", {{"scans_available", reg.scans_available},
                                                {"used_indices", reg.used_indices},
                                                {"scans_detail", detail}});
  return {{"trajectory_source", given.empty() ? std::string("icp") : given},
          {"trajectory_poses", reg.trajectory.size()},
          {"map_points", reg.map.size()},
          {"path_length_m", pathLength(reg.trajectory)},
          {"compute_wall_s", reg.wall_s},
          {"scans", scanSummaryJson(reg.scans, reg.scans_available)},
          {"icp", icpSummaryJson(reg.scans)}};
}

json DenseStage::run(StageContext& ctx) {
  const RegistrationFiles reg = loadRegistrationFiles(ctx.upstream(kStageRegistration).dir);
  const DenseCloudResult d =
      writeDenseCloud(ctx.scans, reg.trajectory, reg.used_indices, ctx.dir / "dense.ply",
                      ctx.params.getDouble("dense_max_range_m"), ctx.progress);
  return {{"points", d.points}, {"scans", d.scans}, {"compute_wall_s", d.wall_s}};
}

}  // namespace wl
