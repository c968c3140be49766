// Algorithm 1 (registerSequence) on a simulated mission, scored against its truth: the
// figures docs/registration.md reports (ATE RMSE as % of path, registration wall time, peak RSS,
// rejected scans by reason) and, per used scan, the error of the estimated motion since the
// previous used scan against the true motion (what localises a failure).
//   bench_sim_registration MISSION [--set key=value ...] [--runs N] [--out file.json]
//                          [--label text] [--per-scan]
// Parameters are the pipeline's parameter table (waterline-cli reconstruct --help-params).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/common/progress.hpp"
#include "core/eval/trajectory_error.hpp"
#include "core/io/scan_sequence.hpp"
#include "core/io/tum.hpp"
#include "core/mapping/register_sequence.hpp"
#include "core/pipeline/parameter_set.hpp"
#include "core/pipeline/registration_stage.hpp"
#include "core/pipeline/resource_usage.hpp"
#include "core/registration/icp.hpp"
#include "core/registration/voxel_map.hpp"

using namespace wl;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Algorithm 1 on a simulated mission, scored against its truth"};
  std::string mission, out, label;
  std::vector<std::string> sets;
  int runs = 1;
  bool per_scan = false;
  app.add_option("mission", mission, "mission folder with truth/")->required();
  app.add_option("--set", sets, "parameter key=value (repeatable)");
  app.add_option("--runs", runs, "repetitions (median wall time)");
  app.add_option("--out", out, "append the result to this JSON array file");
  app.add_option("--label", label, "label of this configuration in the JSON");
  app.add_flag("--per-scan", per_scan, "print every used scan's relative motion error");
  std::vector<std::size_t> pair;
  app.add_option("--pair", pair, "register scan j to scan i (cloud target) from identity and truth")
      ->expected(2);
  bool oracle = false, oracle_kd = false;
  app.add_flag("--oracle-kd", oracle_kd,
               "with --oracle: the target is a k-d tree over the map's points with per-point PCA "
               "normals instead of the voxel map");
  app.add_flag("--oracle", oracle,
               "fine stage only, against a map built from the true poses: its error floor");
  std::vector<double> oracle_perturb;
  double oracle_profile_t = -1;
  app.add_option("--oracle-profile", oracle_profile_t,
                 "with --oracle: at the scan of this time, run the fine stage from the true pose "
                 "shifted along the structure x axis by -0.8..0.8 m and print where it ends");
  app.add_option(
         "--oracle-perturb", oracle_perturb,
         "with --oracle: start each scan this many "
         "degrees (roll; pitch -0.7x, yaw 0.5x) and metres (x; y -0.5x, z 0.3x) off its true pose")
      ->expected(2);
  CLI11_PARSE(app, argc, argv);
  try {
    ParameterSet ps;
    for (const auto& kv : sets) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos) throw UsageError("--set expects key=value, got " + kv);
      ps.setFromText(kv.substr(0, eq), kv.substr(eq + 1));
    }
    const RegistrationParams rp = registrationParamsFrom(ps);
    const ScanSequence seq = ScanSequence::open(mission);
    const Trajectory truth = readTum(fs::path(mission) / "truth" / "trajectory.tum");
    if (pair.size() == 2) {
      const auto pi = prepareScan(seq.load(pair[0]), pair[0], rp);
      const auto pj = prepareScan(seq.load(pair[1]), pair[1], rp);
      const Pose Ti = interpolate(truth, seq.timestamp(pair[0]));
      const Pose Tj = interpolate(truth, seq.timestamp(pair[1]));
      const Pose rel = Ti.inverse() * Tj;
      std::printf("true motion %.3f m %.2f deg; %zu / %zu sampled points\n",
                  rel.translation().norm(), rotationAngleDeg(rel.linear()), pi.sampled.size(),
                  pj.sampled.size());
      IcpParams ip = rp.fine.icp;
      ip.max_correspondence_m = rp.fine.correspondence_m > 0 ? rp.fine.correspondence_m : 1.0;
      for (const auto& [name, init] :
           {std::pair<const char*, Pose>{"truth", rel}, {"identity", Pose::Identity()}}) {
        for (double bound : {ip.max_correspondence_m, 2.0, 4.0}) {
          IcpParams q = ip;
          q.max_correspondence_m = bound;
          const IcpResult r = icp(pi.sampled, pj.sampled, init, q);
          const Pose e = rel.inverse() * r.transform;
          std::printf(
              "from %-8s bound %.1f: err %.3f m %.2f deg it %d conv %d good %.2f res %.3f deg "
              "%.2f\n",
              name, bound, e.translation().norm(), rotationAngleDeg(e.linear()), r.iterations,
              r.converged, r.goodness, r.residual_rmse_m, r.degeneracy);
        }
      }
      return 0;
    }
    if (oracle) {
      // The fine stage alone (the configured ICP against the voxel map), each scan from its
      // true pose, the map built from the true poses of the scans before it: what the
      // fine stage itself adds to the error, with no earlier error fed back through the map.
      VoxelMap map(rp.map.voxel_m, rp.map.points_per_voxel);
      IcpParams ip = rp.fine.icp;
      ip.max_correspondence_m = rp.fine.correspondence_m > 0 ? rp.fine.correspondence_m : 1.0;
      const std::size_t stride =
          std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(rp.dt_s * 10)));
      std::vector<double> et, er;
      for (std::size_t i = 0; i < seq.size(); i += stride) {
        const PreparedScan s = prepareScan(seq.load(i), i, rp);
        if (s.sampled.empty()) continue;
        const Pose T = interpolate(truth, s.t);
        if (!map.empty() && oracle_profile_t >= 0 && std::abs(s.t - oracle_profile_t) < 0.05) {
          for (double dx = -0.8; dx <= 0.801; dx += 0.05) {
            Pose T0 = T;
            T0.translation().x() += dx;
            IcpParams one = ip;
            const IcpResult r0 = [&] {
              one.max_iterations = 1;
              return icp(map, s.sampled, T0, one);
            }();
            const IcpResult r = icp(map, s.sampled, T0, ip);
            const Eigen::Vector3d d = r.transform.translation() - T.translation();
            std::printf(
                "dx %+.2f -> end err [%+.3f %+.3f %+.3f] %.3f deg it %d res %.4f corr %zu  start "
                "res %.4f\n",
                dx, d.x(), d.y(), d.z(), rotationAngleDeg((T.inverse() * r.transform).linear()),
                r.iterations, r.residual_rmse_m, r.correspondences, r0.residual_rmse_m);
          }
          return 0;
        }
        if (!map.empty()) {
          // Optionally from a perturbed start: does the fine stage come back (its basin)?
          const double a = oracle_perturb.size() == 2 ? oracle_perturb[0] : 0.0;
          const double m = oracle_perturb.size() == 2 ? oracle_perturb[1] : 0.0;
          const Pose T0 = T * poseFromXyzRpyDeg(Eigen::Vector3d(m, -0.5 * m, 0.3 * m),
                                                Eigen::Vector3d(a, -0.7 * a, 0.5 * a));
          const IcpResult r =
              oracle_kd ? icp(IcpCloudTarget(map.pointCloud(), ip.normal_neighbours, true),
                              s.sampled, T0, ip)
                        : icp(map, s.sampled, T0, ip);
          const Pose e = T.inverse() * r.transform;
          et.push_back(e.translation().norm());
          er.push_back(rotationAngleDeg(e.linear()));
          if (per_scan)
            std::printf("t=%7.2f err %.3f m %.3f deg it %d res %.3f corr %zu/%zu\n", s.t, et.back(),
                        er.back(), r.iterations, r.residual_rmse_m, r.correspondences,
                        s.sampled.size());
        }
        map.insert(s.sampled, T);
        map.removeFarFrom(T.translation(), rp.map.radius_m);
      }
      std::printf("oracle: %zu scans, error median %.4f m %.4f deg, max %.3f m %.3f deg\n",
                  et.size(), median(et), median(er),
                  et.empty() ? 0 : *std::max_element(et.begin(), et.end()),
                  er.empty() ? 0 : *std::max_element(er.begin(), er.end()));
      return 0;
    }
    std::vector<double> walls;
    SequenceRegistration reg;
    resetPeakRss();
    for (int r = 0; r < std::max(runs, 1); ++r) {
      Progress progress;
      reg = registerSequence(seq, rp, progress);
      walls.push_back(reg.wall_s);
    }
    const double peak_mb = peakRssMb();
    if (per_scan)
      for (const auto& s : reg.scans)
        std::printf(
            "scan %4zu t=%6.2f %-16s it %3d good %.2f corr %6zu/%6zu res %.3f deg %.2f corr %.2f m "
            "%.1f deg\n",
            s.index, s.t, scanStatusName(s.status), s.iterations, s.goodness, s.correspondences,
            s.points_sampled, s.residual_m, s.degeneracy, s.correction_m, s.correction_deg);
    const TrajectoryError te = computeTrajectoryError(reg.trajectory, truth);
    std::map<std::string, int> reasons;
    for (const auto& s : reg.scans)
      if (s.status != ScanStatus::Used) ++reasons[scanStatusName(s.status)];
    // Relative motion errors between consecutive used scans.
    std::vector<double> rel_t, rel_r;
    const auto& A = te.poses;
    for (std::size_t i = 1; i < A.size(); ++i) {
      const Pose est = A.result[i - 1].inverse() * A.result[i];
      const Pose tru = A.truth[i - 1].inverse() * A.truth[i];
      const Pose e = tru.inverse() * est;
      rel_t.push_back(e.translation().norm());
      rel_r.push_back(rotationAngleDeg(e.linear()));
      if (per_scan)
        std::printf("  t=%7.2f  err %.3f m %.2f deg   true motion %.2f m %.2f deg\n", A.t[i],
                    rel_t.back(), rel_r.back(), tru.translation().norm(),
                    rotationAngleDeg(tru.linear()));
    }
    json j = {
        {"label", label},
        {"mission", mission},
        {"parameters", sets},
        {"scans_available", reg.scans_available},
        {"scans_used", reg.trajectory.size()},
        {"rejected", reasons},
        {"wall_s_median", median(walls)},
        {"wall_s_runs", walls},
        {"peak_rss_mb", peak_mb},
        {"ate_rmse_m", te.ate.rmse_m},
        {"ate_rmse_pct", te.ate.rmse_pct},
        {"ate_max_m", te.ate.max_m},
        {"ate_best_fit_rmse_m", te.ate_best_fit.rmse_m},
        {"path_length_m", te.truth_path_length_m},
        {"relative_error_m_median", median(rel_t)},
        {"relative_error_m_max", rel_t.empty() ? 0 : *std::max_element(rel_t.begin(), rel_t.end())},
        {"relative_error_deg_median", median(rel_r)},
        {"relative_error_deg_max",
         rel_r.empty() ? 0 : *std::max_element(rel_r.begin(), rel_r.end())}};
    std::printf("%s\n", j.dump(1).c_str());
    if (!out.empty()) {
      json all = json::array();
      if (fs::exists(out)) {
        std::ifstream in(out);
        all = json::parse(in, nullptr, false);
        if (!all.is_array()) all = json::array();
      }
      all.push_back(j);
      std::ofstream o(out + ".tmp");
      o << all.dump(1) << "\n";
      o.close();
      fs::rename(out + ".tmp", out);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sim_registration: %s\n", e.what());
    return 2;
  }
  return 0;
}
