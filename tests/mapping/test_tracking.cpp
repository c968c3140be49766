// Tracking that keeps the track and says when it did not (core/mapping/register_sequence,
// track_summary, core/registration/global_alignment), on a simulated jetty:
//  - global alignment finds a scan's pose in the map from no guess at all;
//  - a 6 s blackout (scans missing from the folder) is bridged: the poses after it are
//    right again, and the summary reports one lost interval over the gap;
//  - at dt = 3 s tracking scans keep every gap within the coarse stage's reach;
//  - when the structure itself changes (the scans after 20 s are of another scene), the
//    run ends with a short tracked share, and `waterline-cli reconstruct` exits 4 with a
//    warning naming the lost interval.
#include <QtTest/QtTest>
#include <cmath>
#include <fstream>

#include "core/common/progress.hpp"
#include "core/io/json_file.hpp"
#include "core/io/scan_sequence.hpp"
#include "core/io/tum.hpp"
#include "core/mapping/register_sequence.hpp"
#include "core/pipeline/parameter_set.hpp"
#include "core/pipeline/registration_stage.hpp"
#include "core/registration/global_alignment.hpp"
#include "core/registration/voxel_grid.hpp"
#include "core/sim/simulator.hpp"
#include "tests/common/cli_runner.hpp"
#include "tests/common/sim_mission.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;
namespace fs = std::filesystem;

namespace {

fs::path g_jetty, g_platform;

// A scan folder of symbolic links to the mission's scans whose time passes keep(t), with
// their time stamps in timestamps.txt (docs/formats.md).
template <class Keep>
fs::path scanFolder(const std::string& name,
                    const std::vector<std::pair<fs::path, Keep>>& sources) {
  const fs::path dir = test::scratchDir(name);
  std::ofstream stamps(dir / "timestamps.txt");
  int k = 0;
  for (const auto& [mission, keep] : sources) {
    const ScanSequence seq = ScanSequence::open(mission);
    for (std::size_t i = 0; i < seq.size(); ++i) {
      if (!keep(seq.timestamp(i))) continue;
      char file[32];
      std::snprintf(file, sizeof file, "%06d.pcd", k++);
      fs::create_symlink(seq.file(i), dir / file);
      stamps << seq.timestamp(i) << "\n";
    }
  }
  return dir;
}

double positionError(const Trajectory& result, const Trajectory& truth, double t) {
  const Pose align = interpolate(truth, result.front().t) * result.front().pose.inverse();
  return ((align * interpolate(result, t)).translation() - interpolate(truth, t).translation())
      .norm();
}

}  // namespace

class TestTracking : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    g_jetty = test::simulatedMission("jetty", 40, 3, "tracking_jetty");
    g_platform = test::simulatedMission("platform", 20, 3, "tracking_platform");
  }

  void globalAlignmentFindsAScanWithoutAGuess() {
    // The map: the platform's scans of the first 5 s, registered; then the scan at 8 s,
    // some 3-4 m further round the platform and turned, relocalised from nothing: global
    // alignment, then the coarse and fine stages from its candidate (registerSequence's
    // recovery). (On the jetty a single scan is ambiguous by the 4 m pillar period; there
    // the region the vehicle can have reached has to decide.)
    const ScanSequence seq = ScanSequence::open(g_platform);
    const Trajectory truth = readTum(g_platform / "truth" / "trajectory.tum");
    RegistrationParams p = registrationParamsFrom(ParameterSet());
    // The geometry of the recovery, not the rejection policy: the scan sees a part of the
    // platform the map lacks, so its residual is above the recent scans' (high_residual).
    p.rejection.max_residual_ratio = 0;
    OnlineRegistration reg(p);
    for (std::size_t i = 0; i <= 50; ++i) reg.add(prepareScan(seq.load(i), i, p));
    QVERIFY(reg.trajectory().size() >= 40);
    const PreparedScan scan = prepareScan(seq.load(80), 80, p);
    // The region the vehicle can have reached in the 3 s since the last pose, as
    // registerSequence's relocalisation gives it (3 m/s; 45 deg/s plus 30 deg of waves).
    const Pose last = reg.trajectory().back().pose;
    const GlobalAlignmentResult g = alignGlobally(
        scan.sampled, reg.coarseMap().pointCloud(), last.translation(), GlobalAlignmentParams{},
        PlausibleRegion{last.translation(), 9.3, last.linear(), 165.0});
    QVERIFY2(g.found, "no consensus found");
    const Pose align =
        interpolate(truth, seq.timestamp(0)) * reg.trajectory().front().pose.inverse();
    const Pose T_true = interpolate(truth, seq.timestamp(80));
    const Pose e_candidate = T_true.inverse() * align * g.transform;
    const ScanRecord r = reg.addFrom(scan, g.transform, ScanRole::Track);
    QVERIFY2(hasPose(r.status), qPrintable(QString::fromStdString(toJson(r).dump())));
    const Pose e = T_true.inverse() * align * reg.trajectory().back().pose;
    qInfo("candidate %.2f m %.2f deg off (inliers %.2f); registered %.3f m %.2f deg off",
          e_candidate.translation().norm(), rotationAngleDeg(e_candidate.linear()),
          g.inlier_fraction, e.translation().norm(), rotationAngleDeg(e.linear()));
    // The candidate is a rough one: among candidates of nearly the best inlier share,
    // global alignment takes the least turn from the last pose, and which one that is
    // depends on the sample consensus's draws, which follow the last bits of the FPFH
    // features; those differ between CPUs (the same sources gave a candidate 1.6 m and 16
    // degrees off on one machine, 2.9 m and 33 degrees on another). Either lies in the
    // basin of the coarse stage (4 m bound) and its attitude search, and from it the
    // registration comes back to within the error of a one-sided view of this small scene
    // (measured 0.10-0.20 m, 0.2-2.9 degrees). The first two checks rule out a candidate
    // far outside that basin (more than 3 m or 45 degrees off, a mirrored one).
    QVERIFY(e_candidate.translation().norm() < 3.0);
    QVERIFY(rotationAngleDeg(e_candidate.linear()) < 45.0);
    QVERIFY(e.translation().norm() < 0.3);
    QVERIFY(rotationAngleDeg(e.linear()) < 4.0);
  }

  void aBlackoutIsBridgedAndReported() {
    const fs::path folder = scanFolder<std::function<bool(double)>>(
        "tracking_blackout", {{g_jetty, [](double t) { return t < 15.0 || t >= 21.0; }}});
    const RegistrationParams p = registrationParamsFrom(ParameterSet());
    const ScanSequence seq = ScanSequence::open(folder);
    const SequenceRegistration r = registerSequence(seq, p, Progress::null());
    const Trajectory truth = readTum(g_jetty / "truth" / "trajectory.tum");
    const TrackSummary s =
        summariseTrack(r.scans, seq.timestamp(0), seq.timestamp(seq.size() - 1), p.dt_s,
                       scanPeriod(seq), r.recovery, p.tracking.min_tracked_pct);
    qInfo("tracked %.1f %%, %zu lost, relocalisations %d; error at 30 s %.3f m, at 39 s %.3f m",
          s.tracked_pct, s.lost_intervals.size(), s.recovery.relocalisations,
          positionError(r.trajectory, truth, 30.0), positionError(r.trajectory, truth, 39.0));
    // The gap is 6 s of 40: the rest is tracked.
    QCOMPARE(s.lost_intervals.size(), std::size_t{1});
    // Lost: from half a map period after the last pose before the gap to half a period
    // before the first after it (track_summary.hpp).
    QVERIFY(s.lost_intervals[0].start_s > 14.5 && s.lost_intervals[0].start_s < 16.0);
    QVERIFY(s.lost_intervals[0].end_s > 20.0 && s.lost_intervals[0].end_s < 21.5);
    QCOMPARE(QString::fromStdString(s.lost_intervals[0].reason), QString("no_scans"));
    QVERIFY(s.tracked_pct > 80 && s.tracked_pct < 88);
    // After the gap the poses are right again (the fine stage's own level, not metres).
    QVERIFY(positionError(r.trajectory, truth, 30.0) < 0.3);
    QVERIFY(positionError(r.trajectory, truth, 39.0) < 0.3);
  }

  void aLongDtKeepsTheGapsWithinTheCoarseReach() {
    // dt = 3 s: the motion the constant-velocity model cannot predict (max_accel * gap^2
    // = 13.5 m) is beyond the coarse stage's 4 m reach, so tracking scans cut every gap to
    // at most sqrt(4 / 1.5) = 1.63 s; the map keeps its one scan per 3 s.
    ParameterSet ps;
    ps.set("dt_s", 3.0);
    const RegistrationParams p = registrationParamsFrom(ps);
    const SequenceRegistration r =
        registerSequence(ScanSequence::open(g_jetty), p, Progress::null());
    const Trajectory truth = readTum(g_jetty / "truth" / "trajectory.tum");
    double max_gap = 0;
    for (std::size_t k = 1; k < r.trajectory.size(); ++k)
      max_gap = std::max(max_gap, r.trajectory[k].t - r.trajectory[k - 1].t);
    std::size_t map_scans = 0;
    for (const auto& rec : r.scans) map_scans += rec.status == ScanStatus::Used;
    const double err = positionError(r.trajectory, truth, 35.0);
    qInfo("dt 3 s: %zu poses, %zu map scans, largest gap %.2f s, error at 35 s %.3f m",
          r.trajectory.size(), map_scans, max_gap, err);
    QVERIFY2(max_gap < 1.63 + 0.15, "a gap beyond the coarse reach (plus one scan period)");
    // 40 s at dt 3 after the 1 s bootstrap: ~13 grid scans and the bootstrap's 10.
    QVERIFY(map_scans >= 20 && map_scans <= 30);
    QVERIFY(err < 0.3);
  }

  void aChangedStructureIsReportedAsLostAndExitsFour() {
    // 0-20 s of the jetty, then 20 s of a floating platform: nothing of the map is seen
    // again, so neither tracking nor relocalisation nor a segment can rejoin it.
    const fs::path folder = scanFolder<std::function<bool(double)>>(
        "tracking_changed",
        {{g_jetty, [](double t) { return t < 20.0; }}, {g_platform, [](double) { return true; }}});
    // The platform's scans restart at t = 0: shift them after the jetty's.
    {
      std::ifstream in(folder / "timestamps.txt");
      std::vector<double> t;
      for (double x; in >> x;) t.push_back(x);
      std::ofstream out(folder / "timestamps.txt");
      for (std::size_t i = 0; i < t.size(); ++i) out << (i < 200 ? t[i] : 20.0 + t[i]) << "\n";
    }
    const fs::path out = test::scratchDir("tracking_changed_out");
    const test::CliRun cli =
        test::runCli({"reconstruct", QString::fromStdString(folder.string()), "--out",
                      QString::fromStdString(out.string()), "--mode", "online"},
                     600000);
    const QString err = cli.err;
    qInfo("%s", qPrintable(err.trimmed()));
    QCOMPARE(cli.code, 4);
    QVERIFY(err.contains("warning: only"));
    const nlohmann::json report = readJsonFile(out / "report.json");
    const double tracked = report["track"]["tracked_pct"].get<double>();
    QVERIFY2(tracked > 40 && tracked < 65, qPrintable(QString::number(tracked)));
    QVERIFY(!report["track"]["ok"].get<bool>());
    QVERIFY(!report["track"]["lost_intervals"].empty());
    QVERIFY(report["track"]["segments_started"].get<int>() >= 1);
    QCOMPARE(report["track"]["segments_joined"].get<int>(), 0);
  }
};

QTEST_GUILESS_MAIN(TestTracking)
#include "test_tracking.moc"
