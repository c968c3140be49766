// The fine stage's along-track hypotheses (fine_hypothesis_m, core/mapping/
// fine_alignment.cpp) on the simulated jetty, where they matter: its transverse beams and
// pillar rows leave the fine ICP false minima ~0.36-0.45 m along the jetty, and the
// coarse stage often hands it a start 0.2-0.6 m off along the track (surge in waves).
// Without the hypotheses whole stretches of the trajectory lock ~0.45 m off; with them
// the along-track error stays at the run's drift (~0.1 m at the seaward end, 50-58 s).
// Both halves are checked, so the test cannot pass by accident if the simulated scene
// stops producing the false minima.
#include <QtTest/QtTest>
#include <algorithm>
#include <cmath>

#include "core/common/progress.hpp"
#include "core/io/scan_sequence.hpp"
#include "core/io/tum.hpp"
#include "core/mapping/online_registration.hpp"
#include "core/mapping/register_sequence.hpp"
#include "core/pipeline/parameter_set.hpp"
#include "core/pipeline/registration_stage.hpp"
#include "core/sim/simulator.hpp"
#include "tests/common/sim_mission.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;
namespace fs = std::filesystem;

namespace {

fs::path g_mission;

// Largest along-jetty (structure x) position error over the registered poses, after the
// first-pose alignment of docs/metrics.md (T_align = T_truth(t0) T_result(t0)^-1).
double maxAlongTrackError(const Trajectory& result, const Trajectory& truth) {
  const Pose align = interpolate(truth, result.front().t) * result.front().pose.inverse();
  double worst = 0;
  for (const StampedPose& p : result) {
    const Eigen::Vector3d e =
        (align * p.pose).translation() - interpolate(truth, p.t).translation();
    worst = std::max(worst, std::abs(e.x()));
  }
  return worst;
}

struct Outcome {
  std::size_t poses = 0;
  double max_along_track_m = 0;
};

Outcome registerAndMeasure(double hypothesis_m, bool adaptive_tracking) {
  // The product's defaults (parameter table): s = 0.18 m, dt = 1 s.
  RegistrationParams p = registrationParamsFrom(ParameterSet());
  p.fine.hypothesis_m = hypothesis_m;
  p.tracking.adaptive = adaptive_tracking;
  const SequenceRegistration r =
      registerSequence(ScanSequence::open(g_mission), p, Progress::null());
  return {r.trajectory.size(),
          maxAlongTrackError(r.trajectory, readTum(g_mission / "truth" / "trajectory.tum"))};
}

}  // namespace

class TestAlongTrack : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    // 70 s of the jetty mission (seed 1): the close loop's first long leg, the seaward
    // end and part of the way back, where the false minima were found (bench_sim_
    // registration --oracle-profile). Full azimuth resolution: the minima depend on the
    // scan's sampling of the beams.
    g_mission = test::simulatedMission("jetty", 70, 1, "along_track_mission");
  }

  void withoutHypothesesStretchesLockOffAlongTrack() {
    // The dt grid alone (no tracking scans), no hypotheses. Measured 0.46 m: a false
    // minimum, not noise (the fine stage's error floor on this scene is ~1 cm,
    // docs/registration.md). Every scan of the grid must be registered, or the error
    // would measure a lost track instead.
    const Outcome o = registerAndMeasure(0.0, false);
    qInfo("max along-track error without hypotheses: %.3f m over %zu poses", o.max_along_track_m,
          o.poses);
    QVERIFY2(o.poses >= 75,
             "the grid's scans (70 s at dt = 1 s, plus the 1 s bootstrap) were not all registered");
    QVERIFY2(o.max_along_track_m > 0.3,
             "the premise of this test: the jetty's false minima ~0.4 m along the track");
  }

  void hypothesesKeepTheAlongTrackErrorSmall() {
    // Measured 0.13 m. The bound 0.25 m: the run's drift reaches 0.1 m at the seaward end
    // (in the false minima's direction), and a scan left in one sits 0.40-0.47 m off.
    const Outcome o = registerAndMeasure(0.4, false);
    qInfo("max along-track error with hypotheses: %.3f m over %zu poses", o.max_along_track_m,
          o.poses);
    QVERIFY(o.poses >= 75);
    QVERIFY2(o.max_along_track_m < 0.25, "a scan stayed in a false minimum along the track");
  }

  void theDefaultsKeepTheAlongTrackErrorSmall() {
    // What a user gets: hypotheses and adaptive tracking scans together (the tracking
    // scans re-register a doubtful grid scan from closer; the hypotheses catch a false
    // minimum whose fit looks as good as the true one's, which is what generalized ICP
    // leaves on this scene: without hypotheses, a tracking-scan run keeps one scan 0.40 m
    // off with the recent scans' overlap and residual). Measured 0.175 m (one scan at
    // the seaward end, 50 s).
    const Outcome o = registerAndMeasure(0.4, true);
    qInfo("max along-track error at the defaults: %.3f m over %zu poses", o.max_along_track_m,
          o.poses);
    QVERIFY(o.poses >= 75);
    QVERIFY2(o.max_along_track_m < 0.25, "a scan stayed in a false minimum along the track");
  }
};

QTEST_GUILESS_MAIN(TestAlongTrack)
#include "test_along_track.moc"
