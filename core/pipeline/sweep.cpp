#include "core/pipeline/sweep.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>

#include "core/common/error.hpp"
#include "core/eval/trajectory_difference.hpp"
#include "core/eval/trajectory_error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/scan_sequence.hpp"
#include "core/io/tum.hpp"
#include "core/mapping/register_sequence.hpp"
#include "core/pipeline/registration_stage.hpp"
#include "core/pipeline/resource_usage.hpp"

namespace wl {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string runName(double dt, double s) {
  char b[64];
  std::snprintf(b, sizeof b, "dt%g_s%g", dt, s);
  return b;
}

json diffJson(const TrajectoryDifference& d) {
  return {
      {"common_poses", d.common}, {"rms_m", d.rms_m}, {"max_m", d.max_m}, {"rms_deg", d.rms_deg}};
}

}  // namespace

json runSweep(const SweepOptions& o, Progress& progress) {
  if (o.dt_s.empty() || o.cell_size_m.empty())
    throw UsageError("sweep: --dt and --cell-size need values");
  const ScanSequence seq = ScanSequence::open(o.input);
  if (seq.empty()) throw InputError(o.input, "no LiDAR scans found");
  std::vector<double> dts = o.dt_s;
  std::sort(dts.begin(), dts.end());
  dts.erase(std::unique(dts.begin(), dts.end()), dts.end());
  std::optional<Trajectory> truth;
  if (seq.mission() && seq.mission()->hasTruth())
    truth = readTum(seq.root() / "truth" / "trajectory.tum");

  fs::create_directories(o.out_dir / "runs");
  json runs = json::array();
  std::map<std::pair<double, double>, Trajectory> trajs;
  for (double s : o.cell_size_m) {
    for (double dt : dts) {
      ParameterSet p = o.params;
      p.set("dt_s", dt);  // validated against the table
      p.set("cell_size_m", s);
      const RegistrationParams rp = registrationParamsFrom(p);
      progress.setStage("sweep " + runName(dt, s));
      SequenceRegistration reg = registerSequence(seq, rp, progress);
      const fs::path dir = o.out_dir / "runs" / runName(dt, s);
      fs::create_directories(dir);
      if (!reg.trajectory.empty()) writeTum(dir / "trajectory.tum", reg.trajectory);
      json run = {{"name", runName(dt, s)},
                  {"dt_s", dt},
                  {"cell_size_m", s},
                  {"wall_s", reg.wall_s},
                  {"scans_read", reg.scans.size()},
                  {"scans_used", reg.trajectory.size()},
                  {"scans_rejected", reg.rejected()},
                  {"scans", scanSummaryJson(reg.scans, reg.scans_available)},
                  {"icp", icpSummaryJson(reg.scans)},
                  {"path_length_m", pathLength(reg.trajectory)},
                  {"trajectory", (fs::path("runs") / runName(dt, s) / "trajectory.tum").string()}};
      if (truth && !reg.trajectory.empty()) {
        // The same figure as `evaluate` (core/eval, docs/metrics.md).
        const TrajectoryError e = computeTrajectoryError(reg.trajectory, *truth);
        run["ate"] = {{"poses", e.ate.poses},
                      {"rmse_m", e.ate.rmse_m},
                      {"rmse_pct", e.ate.rmse_pct},
                      {"truth_path_length_m", e.truth_path_length_m},
                      {"alignment", "first pose"}};
      }
      trajs[{s, dt}] = std::move(reg.trajectory);
      runs.push_back(run);
    }
  }
  // Fig. 5 analysis: difference to the finest dt, and to the next finer dt, per cell size.
  for (auto& run : runs) {
    const double s = run["cell_size_m"], dt = run["dt_s"];
    const Trajectory& mine = trajs[{s, dt}];
    const Trajectory& finest = trajs[{s, dts.front()}];
    run["diff_to_finest_dt"] = diffJson(trajectoryDifference(mine, finest));
    run["finest_dt_s"] = dts.front();
    auto it = std::find(dts.begin(), dts.end(), dt);
    if (it != dts.begin()) {
      run["diff_to_next_finer_dt"] = diffJson(trajectoryDifference(mine, trajs[{s, *(it - 1)}]));
      run["next_finer_dt_s"] = *(it - 1);
    }
  }
  json out = {{"input", fs::absolute(o.input).string()},
              {"scans_available", seq.size()},
              {"parameters", o.params.toJson()},
              {"has_truth", truth.has_value()},
              {"comparison",
               "RMS position difference at the coarser run's time stamps, finer run "
               "interpolated (seed paper Fig. 5)"},
              {"runs", runs},
              {"peak_rss_mb", peakRssMb()}};
  AtomicFile f(o.out_dir / "sweep.json");
  f.stream() << out.dump(1) << "\n";
  f.commit();
  return out;
}

}  // namespace wl
