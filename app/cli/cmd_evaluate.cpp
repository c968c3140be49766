// waterline-cli evaluate RESULT_DIR --truth MISSION_DIR: measures a reconstruction against
// a simulated mission's truth, prints a table and writes RESULT_DIR/metrics.json
// (docs/contract.md; every figure is defined in docs/metrics.md).
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/command_registry.hpp"
#include "core/eval/evaluation.hpp"
#include "core/eval/metrics_json.hpp"

namespace {

struct Options {
  std::string result;
  std::string truth;
  std::vector<double> rpe_lengths_m = {10.0};
  bool json = false;
};

std::string fmt(const std::optional<double>& v, const char* f) {
  if (!v) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, *v);
  return buf;
}

void row(const char* name, const std::string& all, const std::string& above,
         const std::string& below) {
  std::printf("  %-26s %12s %12s %12s\n", name, all.c_str(), above.c_str(), below.c_str());
}

void printTable(const wl::Evaluation& ev) {
  const auto& t = ev.trajectory;
  std::printf("Trajectory (%zu poses matched, %zu unmatched; truth path %.2f m)\n", t.poses.size(),
              t.poses.unmatched, t.truth_path_length_m);
  std::printf("  ATE RMSE (first pose)      %10.4f m  %8.4f %%   (median %.4f m, max %.4f m)\n",
              t.ate.rmse_m, t.ate.rmse_pct, t.ate.median_m, t.ate.max_m);
  std::printf("  ATE RMSE (best fit)        %10.4f m  %8.4f %%\n", t.ate_best_fit.rmse_m,
              t.ate_best_fit.rmse_pct);
  for (const auto& s : ev.rpe.per_length) {
    if (s.segments == 0) {
      std::printf("  RPE over %5.1f m           n/a (path shorter than the segment)\n", s.length_m);
      continue;
    }
    std::printf("  RPE over %5.1f m           %10.4f %%  %8.5f deg/m (%zu segments)\n", s.length_m,
                s.trans_pct, s.rot_deg_per_m, s.segments);
  }
  std::printf("\nSurface from %s (%zu samples; %s)\n", ev.mesh_source.c_str(),
              ev.reconstruction_samples, ev.structure_rule.c_str());
  row("", "all", "above", "below");
  const auto& s = ev.surface;
  row("accuracy mean [m]", fmt(s.all.accuracy_mean_m, "%.4f"), fmt(s.above.accuracy_mean_m, "%.4f"),
      fmt(s.below.accuracy_mean_m, "%.4f"));
  row("accuracy p95 [m]", fmt(s.all.accuracy_p95_m, "%.4f"), fmt(s.above.accuracy_p95_m, "%.4f"),
      fmt(s.below.accuracy_p95_m, "%.4f"));
  row("completeness (0.10 m) [%]", fmt(s.all.completeness_pct, "%.2f"),
      fmt(s.above.completeness_pct, "%.2f"), fmt(s.below.completeness_pct, "%.2f"));
  row("observed by sensors [%]", fmt(s.all.observed_pct, "%.2f"), fmt(s.above.observed_pct, "%.2f"),
      fmt(s.below.observed_pct, "%.2f"));
  row("completeness of obs. [%]", fmt(s.all.completeness_observed_pct, "%.2f"),
      fmt(s.above.completeness_observed_pct, "%.2f"),
      fmt(s.below.completeness_observed_pct, "%.2f"));
  row("truth area [m^2]", fmt(s.all.truth_area_m2, "%.1f"), fmt(s.above.truth_area_m2, "%.1f"),
      fmt(s.below.truth_area_m2, "%.1f"));
  if (!ev.observed_file.empty())
    std::printf(
        "  observed: %s, %zu points (%zu LiDAR, %zu sonar); a truth sample is observed within 0.10 "
        "m"
        " of one\n",
        ev.observed_file.c_str(), ev.observed_points, ev.observed_lidar_points,
        ev.observed_sonar_points);
  if (!ev.observed_note.empty()) std::printf("  observed: %s\n", ev.observed_note.c_str());
  std::printf("\nCharacteristic lengths        L [m]    W [m]    D [m]    L/W      L/D\n");
  const auto line = [](const char* name, const wl::CharacteristicLengths& l) {
    std::printf("  %-24s %8.2f %8.2f %8.2f %8.3f %8.3f\n", name, l.L_m, l.W_m, l.D_m,
                l.W_m > 0 ? l.L_m / l.W_m : 0.0, l.D_m > 0 ? l.L_m / l.D_m : 0.0);
  };
  line("reconstruction", ev.reconstruction_lengths);
  line("truth (measured)", ev.truth_lengths);
  if (ev.truth_lengths_observed) line("truth (observed part)", *ev.truth_lengths_observed);
  if (ev.declared_lengths) line("truth.json (declared)", *ev.declared_lengths);
  std::printf("  ratio error                %s %%\n", fmt(ev.ratio_error_pct, "%.2f").c_str());
  std::printf("  ratio error, observed part %s %%\n",
              fmt(ev.ratio_error_observed_pct, "%.2f").c_str());
}

const bool registered = wl::cli::registerCommand(
    {"evaluate",
     "Measure a reconstruction against a simulated mission's truth; writes metrics.json",
     [](CLI::App& sub) -> wl::cli::Runner {
       auto opt = std::make_shared<Options>();
       sub.add_option("result", opt->result,
                      "Reconstruction output folder (trajectory.tum, mesh.ply|dense.ply|map.ply)")
           ->required();
       sub.add_option("--truth", opt->truth, "Mission folder holding truth/ (written by simulate)")
           ->required();
       sub.add_option("--rpe-length", opt->rpe_lengths_m,
                      "RPE segment length(s) in metres (default 10)")
           ->check(CLI::PositiveNumber);
       sub.add_flag("--json", opt->json, "Print metrics.json to stdout instead of the table");
       return [opt] {
         wl::EvaluationParams p;
         p.rpe.segment_lengths_m = opt->rpe_lengths_m;
         const wl::Evaluation ev =
             wl::evaluateDirectories(opt->result, opt->truth, p, wl::cli::progress());
         const std::filesystem::path out = std::filesystem::path(opt->result) / "metrics.json";
         wl::writeMetricsJson(out, ev);
         if (opt->json) {
           std::cout << wl::metricsJson(ev).dump(2) << "\n";
         } else {
           printTable(ev);
           std::printf("\nwrote %s\n", out.string().c_str());
         }
         return 0;
       };
     }});

}  // namespace
