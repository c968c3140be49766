#include "core/eval/metrics_json.hpp"

#include <iomanip>

#include "core/io/atomic_file.hpp"

namespace wl {
namespace {

using nlohmann::json;

json opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json surfaceKeys(const SurfaceStats& s) {
  return {{"mesh_accuracy_mean_m", opt(s.accuracy_mean_m)},
          {"mesh_accuracy_p95_m", opt(s.accuracy_p95_m)},
          {"mesh_completeness_pct", opt(s.completeness_pct)},
          {"observed_pct", opt(s.observed_pct)},
          {"mesh_completeness_observed_pct", opt(s.completeness_observed_pct)}};
}

json surfaceDetails(const SurfaceStats& s) {
  return {{"accuracy_samples", s.accuracy_samples},
          {"completeness_samples", s.completeness_samples},
          {"truth_area_m2", s.truth_area_m2},
          {"observed_samples", s.observed_samples},
          {"observed_complete_samples", s.observed_complete_samples}};
}

json ate(const AteStats& a) {
  return {{"poses", a.poses},   {"rmse_m", a.rmse_m},     {"rmse_pct", a.rmse_pct},
          {"mean_m", a.mean_m}, {"median_m", a.median_m}, {"max_m", a.max_m}};
}

json lengths(const CharacteristicLengths& l) {
  return {{"L_m", l.L_m}, {"W_m", l.W_m}, {"D_m", l.D_m}};
}

}  // namespace

json metricsJson(const Evaluation& ev) {
  const bool has_traj = ev.trajectory.poses.size() > 0;
  const auto traj = [&](double v) { return has_traj ? json(v) : json(nullptr); };
  const auto rpe = [&](double v) { return ev.rpe.valid() ? json(v) : json(nullptr); };
  json j = surfaceKeys(ev.surface.all);
  j["ate_rmse_m"] = traj(ev.trajectory.ate.rmse_m);
  j["ate_rmse_pct"] = traj(ev.trajectory.ate.rmse_pct);
  j["rpe_trans_pct"] = rpe(ev.rpe.trans_pct);
  j["rpe_rot_deg_per_m"] = rpe(ev.rpe.rot_deg_per_m);
  j["above"] = surfaceKeys(ev.surface.above);
  j["below"] = surfaceKeys(ev.surface.below);
  j["ratio_error_pct"] = opt(ev.ratio_error_pct);
  j["ratio_error_observed_pct"] = opt(ev.ratio_error_observed_pct);
  j["mesh_source"] = ev.mesh_source;

  json d;
  d["ate_first_pose"] = ate(ev.trajectory.ate);
  d["ate_best_fit"] = ate(ev.trajectory.ate_best_fit);
  d["unmatched_poses"] = ev.trajectory.poses.unmatched;
  d["truth_path_length_m"] = ev.trajectory.truth_path_length_m;
  json per = json::array();
  for (const RpeSegmentStats& s : ev.rpe.per_length)
    per.push_back({{"length_m", s.length_m},
                   {"segments", s.segments},
                   {"trans_pct", s.segments ? json(s.trans_pct) : json(nullptr)},
                   {"rot_deg_per_m", s.segments ? json(s.rot_deg_per_m) : json(nullptr)}});
  d["rpe_segments"] = per;
  d["reconstruction_samples"] = ev.reconstruction_samples;
  d["excluded_reconstruction_samples"] = ev.surface.excluded_reconstruction_samples;
  d["excluded_truth_faces"] = ev.surface.excluded_truth_faces;
  d["structure_rule"] = ev.structure_rule;
  d["surface"] = {{"all", surfaceDetails(ev.surface.all)},
                  {"above", surfaceDetails(ev.surface.above)},
                  {"below", surfaceDetails(ev.surface.below)}};
  d["observed"] = {{"file", ev.observed_file.empty() ? json(nullptr) : json(ev.observed_file)},
                   {"points", ev.observed_points},
                   {"lidar_points", ev.observed_lidar_points},
                   {"sonar_points", ev.observed_sonar_points},
                   {"note", ev.observed_note.empty() ? json(nullptr) : json(ev.observed_note)}};
  d["lengths_reconstruction"] = lengths(ev.reconstruction_lengths);
  d["lengths_truth_measured"] = lengths(ev.truth_lengths);
  d["lengths_truth_observed"] =
      ev.truth_lengths_observed ? lengths(*ev.truth_lengths_observed) : json(nullptr);
  d["lengths_truth_declared"] = ev.declared_lengths ? lengths(*ev.declared_lengths) : json(nullptr);
  j["details"] = d;
  return j;
}

void writeMetricsJson(const std::filesystem::path& file, const Evaluation& ev) {
  AtomicFile out(file);
  out.stream() << std::setw(2) << metricsJson(ev) << "\n";
  out.commit();
}

}  // namespace wl
