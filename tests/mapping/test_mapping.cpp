// core/mapping: Algorithm 1 recovers a known motion, rejects sky-looking scans and failed
// registrations with their reasons, selects one scan every dt, and Algorithm 2's dense
// cloud streams to a PLY that re-reads with the expected count.
#include <QtTest/QtTest>
#include <algorithm>
#include <random>

#include "core/io/ply.hpp"
#include "core/io/scan_sequence.hpp"
#include "core/mapping/dense_cloud.hpp"
#include "core/mapping/online_registration.hpp"
#include "core/mapping/register_sequence.hpp"
#include "core/mapping/rejection_policy.hpp"
#include "core/mapping/streaming_ply_writer.hpp"
#include "tests/common/synthetic_scene.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;

namespace {

// Truth relative to the first used scan: the map frame of docs/contract.md.
Pose truthInMap(double t0, double t) { return test::truePose(t0).inverse() * test::truePose(t); }

RegistrationParams defaults() {
  RegistrationParams p;
  p.fine.icp.point_fallback = false;  // the figures below predate the table's default (true)
  return p;
}

}  // namespace

class TestMapping : public QObject {
  Q_OBJECT
 private slots:
  void recoversTrueMotion() {
    const auto scene = test::quayScene();
    OnlineRegistration reg(defaults());
    double max_err = 0, max_rot = 0;
    for (int k = 0; k <= 20; ++k) {  // 20 s at dt = 1 s, 24 m of path
      const double t = 1.0 * k;
      const ScanRecord r = reg.add(test::syntheticScan(scene, t, 7 + k, 20.0f), k);
      QVERIFY2(r.status == ScanStatus::Used, toJson(r).dump().c_str());
      const Pose& est = reg.trajectory().back().pose;
      const Pose truth = truthInMap(0, t);
      max_err = std::max(max_err, (est.translation() - truth.translation()).norm());
      max_rot = std::max(max_rot, rotationAngleDeg(est.linear().transpose() * truth.linear()));
      if (k > 0) QVERIFY2(r.goodness > 0.5, qPrintable(QString::number(r.goodness)));
    }
    qInfo("max position error %.3f m, rotation %.3f deg over 24 m", max_err, max_rot);
    // 2 cm range noise, fresh samples per scan (20 per m^2) and centroids at s = 0.18 m give a few
    // cm per registration at most, without drift beyond that over 20 registrations:
    // 0.12 m is 0.5 % of the 24 m path (the moving-scene target of docs/registration.md).
    QVERIFY2(max_err < 0.12, qPrintable(QString::number(max_err)));
    QVERIFY2(max_rot < 0.5, qPrintable(QString::number(max_rot)));
    QCOMPARE(reg.trajectory().size(), std::size_t{21});
    QVERIFY(reg.mergedMap().size() > 1000);
  }

  void rejectsAResidualJumpButNotForever() {
    // high_residual: after 6 clean scans (2 cm noise: fine residual ~0.04 m), a scan of
    // the same scene with 0.3 m noise registers (goodness stays high: every point still
    // has a map point within the bound) with a residual several times the recent median:
    // rejected. 5 rejections in a row at most: the 6th such scan is used (the view has
    // changed, the old level no longer applies), and the recent level restarts from it (a
    // level kept from before would reject the next ones five at a time and starve the map
    // of the new view). With the rule off it is used at once.
    const auto scene = test::quayScene();
    auto noisy = [&](double t, unsigned seed) {
      PointCloud c = test::syntheticScan(scene, t, seed, 20.0f);
      std::mt19937 rng(seed);
      std::normal_distribution<float> n(0.f, 0.3f);
      for (auto& p : c.points) p += Eigen::Vector3f(n(rng), n(rng), n(rng));
      return c;
    };
    for (const double ratio : {2.5, 0.0}) {
      RegistrationParams p = defaults();
      p.rejection.max_residual_ratio = ratio;
      // The overlap rule alone (min_overlap_share) would also reject these scans: 0.3 m
      // of noise puts many points beyond the overlap distance. It is checked by its own
      // test (test_tracking); here it is off so the residual rule is what decides.
      p.rejection.min_overlap_share = 0;
      OnlineRegistration reg(p);
      std::size_t i = 0;
      std::vector<double> clean;
      for (; i < 6; ++i) {
        const ScanRecord r = reg.add(test::syntheticScan(scene, 0.5 * i, 10 + i, 20.0f), i);
        QCOMPARE(scanStatusName(r.status), "used");
        if (i > 0) clean.push_back(r.residual_m);
      }
      std::nth_element(clean.begin(), clean.begin() + 2, clean.end());
      const double clean_residual = clean[2];  // the median the rule compares with
      for (int k = 0; k < 6; ++k, ++i) {
        const ScanRecord r = reg.add(noisy(0.5 * i, 100 + i), i);
        qInfo("ratio %.1f scan %zu: residual %.3f (clean median %.3f) goodness %.2f %s", ratio, i,
              r.residual_m, clean_residual, r.goodness, scanStatusName(r.status));
        QVERIFY2(r.registered && r.residual_m > 2.5 * clean_residual,
                 "premise: the noisy scan registers with a much larger residual");
        const bool expect_rejected = ratio > 0 && k < 5;
        QCOMPARE(scanStatusName(r.status), expect_rejected ? "high_residual" : "used");
        if (ratio == 0) break;
        if (k == 5) QCOMPARE(reg.policy().recentResidualM(), r.residual_m);
      }
    }
    QCOMPARE(scanStatusFromName("high_residual"), ScanStatus::HighResidual);
  }

  void overlapCountsPointsAsWellAsShare() {
    // A view that grows (approaching a structure): the share of the scan on the map falls
    // while as many points as before lie on it: not low_overlap, not doubtful. The same
    // share with few points on the map (a lock on the wrong place) is rejected.
    RejectionParams rp;
    rp.max_residual_ratio = 0;
    RejectionPolicy policy(rp);
    auto result = [](double overlap, std::size_t points) {
      FineResult f;
      f.icp.converged = true;
      f.icp.correspondences = points;
      f.icp.source_points = points;
      f.icp.goodness = 0.95;
      f.icp.overlap = overlap;
      f.icp.residual_rmse_m = 0.05;
      return f;
    };
    for (int k = 0; k < 5; ++k) policy.accepted(result(0.9, 500).icp, false, true);
    QCOMPARE(policy.recentOverlap(), 0.9);
    QCOMPARE(policy.recentOverlapPoints(), 450.0);
    MotionPrediction pred;
    pred.correspondence_m = 0.5;
    const auto none = [] { return 0.0; };
    const Verdict grown = policy.judge(result(0.3, 1500), Pose::Identity(), pred, nullptr, none);
    QCOMPARE(scanStatusName(grown.status), "used");
    QVERIFY(!grown.doubtful);
    const Verdict wrong = policy.judge(result(0.3, 500), Pose::Identity(), pred, nullptr, none);
    QCOMPARE(scanStatusName(wrong.status), "low_overlap");
    const Verdict fewer = policy.judge(result(0.6, 500), Pose::Identity(), pred, nullptr, none);
    QCOMPARE(scanStatusName(fewer.status), "used");
    QVERIFY(fewer.doubtful);  // 0.6 < 0.75 x 0.9 and 300 < 0.75 x 450 points
  }

  void predictHeaveChoosesWhetherTheHeightIsExtrapolated() {
    // Moving 1 m/s along x while rising 0.3 m/s: the prediction 0.5 s on extrapolates both
    // with predict_heave (the default); without it, the horizontal motion only, keeping the
    // last height. The bound is the same either way.
    Trajectory poses;
    for (int k = 0; k < 3; ++k) {
      Pose q = Pose::Identity();
      q.translation() = Eigen::Vector3d(0.1 * k, 0, 0.03 * k);
      poses.push_back({0.1 * k, q});
    }
    PredictionParams p;
    p.predict_heave = false;
    const MotionPrediction kept = predictMotion(poses, 0.7, p);
    QVERIFY(std::abs(kept.predicted.translation().x() - 0.7) < 1e-9);
    QVERIFY(std::abs(kept.predicted.translation().z() - 0.06) < 1e-9);
    QVERIFY(std::abs(kept.along.z()) < 1e-9);  // the along-track hypotheses stay level
    QVERIFY(PredictionParams{}.predict_heave);
    p.predict_heave = true;
    const MotionPrediction both = predictMotion(poses, 0.7, p);
    QVERIFY(std::abs(both.predicted.translation().z() - 0.21) < 1e-9);
    QCOMPARE(both.correspondence_m, kept.correspondence_m);
  }

  void heaveSpanTakesTheHeightFromTheLongerSpan() {
    // Level at 1 m/s along x for 1 s, then a last pose 0.1 m too high (an error, not a
    // motion): over 0.1 s that is 1 m/s of heave, extrapolated 0.1 s on as another 0.1 m;
    // from the motion over 1 s, 0.01 m. The horizontal motion is the same either way, and
    // while the poses span less than heave_span_s the height is kept.
    Trajectory poses;
    for (int k = 0; k <= 10; ++k) {
      Pose q = Pose::Identity();
      q.translation() = Eigen::Vector3d(0.1 * k, 0, k == 10 ? 0.1 : 0.0);
      poses.push_back({0.1 * k, q});
    }
    PredictionParams p;
    QCOMPARE(p.heave_span_s, 0.0);
    const MotionPrediction fast = predictMotion(poses, 1.1, p);
    QVERIFY(std::abs(fast.predicted.translation().z() - 0.2) < 1e-9);
    p.heave_span_s = 1.0;
    const MotionPrediction slow = predictMotion(poses, 1.1, p);
    QVERIFY(std::abs(slow.predicted.translation().z() - 0.11) < 1e-9);
    QVERIFY(std::abs(slow.predicted.translation().x() - fast.predicted.translation().x()) < 1e-9);
    Trajectory early(poses.begin() + 8, poses.end());  // 0.2 s of poses
    const MotionPrediction kept = predictMotion(early, 1.1, p);
    QVERIFY(std::abs(kept.predicted.translation().z() - 0.1) < 1e-9);
  }

  void beyondBoundNeedsAConvergedClearlyBetterFit() {
    // A result beyond the motion bound is kept (doubtful) only on a converged fit clearly
    // better than the best within the bound; an ICP that stopped while still moving is
    // sliding, and one far beyond the bound is rejected whatever its fit. Never clipped.
    RejectionParams rp;
    rp.max_residual_ratio = 0;
    RejectionPolicy policy(rp);
    auto result = [](double overlap, bool converged) {
      FineResult f;
      f.icp.converged = converged;
      f.icp.correspondences = 500;
      f.icp.source_points = 500;
      f.icp.goodness = 0.9;
      f.icp.overlap = overlap;
      f.icp.residual_rmse_m = 0.05;
      return f;
    };
    MotionPrediction pred;
    pred.correspondence_m = 0.4;
    Pose moved = Pose::Identity();
    moved.translation() = Eigen::Vector3d(0.8, 0, 0);  // twice the bound
    int asked = 0;
    const auto in_bound = [&] {
      ++asked;
      return 0.5;
    };
    const Verdict better = policy.judge(result(0.6, true), moved, pred, nullptr, in_bound);
    QCOMPARE(scanStatusName(better.status), "used");
    QVERIFY(better.beyond_bound && better.doubtful);
    QCOMPARE(asked, 1);
    const Verdict same = policy.judge(result(0.53, true), moved, pred, nullptr, in_bound);
    QCOMPARE(scanStatusName(same.status), "beyond_motion_bound");  // 0.53 < 0.5 + 0.05
    const Verdict sliding = policy.judge(result(0.9, false), moved, pred, nullptr, in_bound);
    QCOMPARE(scanStatusName(sliding.status), "beyond_motion_bound");
    Pose far = Pose::Identity();
    far.translation() = Eigen::Vector3d(1.3, 0, 0);  // more than 3 x the bound
    const Verdict too_far = policy.judge(result(0.9, true), far, pred, nullptr, in_bound);
    QCOMPARE(scanStatusName(too_far.status), "beyond_motion_bound");
    const Verdict within =
        policy.judge(result(0.5, false), Pose::Identity(), pred, nullptr, in_bound);
    QCOMPARE(scanStatusName(within.status), "used");  // the bound does not apply
    QVERIFY(!within.beyond_bound);
  }

  void rejectsSkyAndFailedRegistrations() {
    const auto scene = test::quayScene();
    OnlineRegistration reg(defaults());
    QCOMPARE(scanStatusName(reg.add(test::syntheticScan(scene, 0, 1, 20.0f), 0).status), "used");
    QCOMPARE(scanStatusName(reg.add(test::syntheticScan(scene, 1, 2, 20.0f), 1).status), "used");
    // Sky-looking: 30 spurious returns (< min_points_per_scan = 1000).
    const ScanRecord sky = reg.add(test::skyScan(2.0, 3), 2);
    QCOMPARE(scanStatusName(sky.status), "too_few_points");
    QVERIFY(!sky.registered);
    // A scan of something else entirely (a random cloud): ICP cannot match it.
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-30, 30);
    PointCloud junk;
    junk.timestamp_s = 2.1;
    for (int i = 0; i < 20000; ++i) junk.points.push_back({u(rng), u(rng), u(rng)});
    const ScanRecord bad = reg.add(junk, 3);
    QVERIFY2(bad.status == ScanStatus::LowGoodness || bad.status == ScanStatus::NotConverged,
             scanStatusName(bad.status));
    QCOMPARE(reg.trajectory().size(), std::size_t{2});  // rejected scans change nothing
    // The next good scan registers from the last good pose.
    const ScanRecord next = reg.add(test::syntheticScan(scene, 2.2, 4, 20.0f), 4);
    QCOMPARE(scanStatusName(next.status), "used");
    const Pose truth = truthInMap(0, 2.2);
    QVERIFY((reg.trajectory().back().pose.translation() - truth.translation()).norm() < 0.1);
  }

  void implausibleJumpRejected() {
    const auto scene = test::quayScene();
    RegistrationParams p = defaults();
    p.rejection.max_jump_m = 0.05;  // any real correction of the prediction exceeds this
    p.prediction.constant_velocity = false;
    OnlineRegistration reg(p);
    reg.add(test::syntheticScan(scene, 0, 1, 20.0f), 0);
    const ScanRecord r = reg.add(test::syntheticScan(scene, 1.0, 2, 20.0f), 1);  // 1.2 m away
    QCOMPARE(scanStatusName(r.status), "implausible_jump");
    QVERIFY(r.correction_m > 0.5);
  }

  void sequenceSelectsEveryDtAndRetriesAfterRejection() {
    const auto dir = test::scratchDir("mapping_sequence");
    const Trajectory truth = test::writeSyntheticFolder(dir, 61, {30}, 30.0f);
    const ScanSequence seq = ScanSequence::open(dir);
    QCOMPARE(seq.size(), std::size_t{61});
    RegistrationParams p = defaults();
    p.dt_s = 1.0;
    p.tracking.bootstrap_s = 0;  // the dt grid alone (bootstrapSelectsEveryScanFirst covers it)
    const SequenceRegistration r = registerSequence(seq, p, Progress::null());
    // Scans 0, 10, 20 used; 30 is sky -> rejected; 31 tried next; then 41? No: the grid
    // of multiples of dt is kept, so 40, 50, 60.
    const std::vector<std::size_t> expected{0, 10, 20, 31, 40, 50, 60};
    QCOMPARE(r.used_indices, expected);
    QCOMPARE(r.scans.size(), std::size_t{8});
    QCOMPARE(scanStatusName(r.scans[3].status), "too_few_points");
    QCOMPARE(r.scans[3].index, std::size_t{30});
    QCOMPARE(r.rejected(), std::size_t{1});
    for (std::size_t k = 0; k < r.trajectory.size(); ++k) {
      const double t = r.trajectory[k].t;
      QVERIFY(std::abs(t - 0.1 * r.used_indices[k]) < 1e-6);
      QVERIFY((r.trajectory[k].pose.translation() - truthInMap(0, t).translation()).norm() < 0.1);
    }
  }

  void bootstrapSelectsEveryScanFirst() {
    const auto dir = test::scratchDir("mapping_bootstrap");
    test::writeSyntheticFolder(dir, 41, {}, 30.0f);
    const ScanSequence seq = ScanSequence::open(dir);
    RegistrationParams p = defaults();
    p.dt_s = 1.0;
    p.tracking.bootstrap_s = 0.5;
    const SequenceRegistration r = registerSequence(seq, p, Progress::null());
    // Every scan during the first 0.5 s (0..5), then the dt grid of the first scan (10,
    // 20, ...), not one shifted to the last bootstrap scan (15, 25, ...).
    const std::vector<std::size_t> expected{0, 1, 2, 3, 4, 5, 10, 20, 30, 40};
    QCOMPARE(r.used_indices, expected);
    QCOMPARE(r.rejected(), std::size_t{0});
  }

  void denseCloudStreamsAndReReads() {
    const auto dir = test::scratchDir("mapping_dense");
    test::writeSyntheticFolder(dir / "scans", 21, {}, 20.0f);
    const ScanSequence seq = ScanSequence::open(dir / "scans");
    RegistrationParams p = defaults();
    p.dt_s = 0.5;
    p.tracking.bootstrap_s = 0;
    const SequenceRegistration r = registerSequence(seq, p, Progress::null());
    QCOMPARE(r.trajectory.size(), std::size_t{5});
    std::size_t expected = 0;
    for (std::size_t i : r.used_indices) expected += seq.load(i).size();  // all within 100 m
    const auto file = dir / "dense.ply";
    const DenseCloudResult d =
        writeDenseCloud(seq, r.trajectory, r.used_indices, file, 100.0, Progress::null());
    QCOMPARE(d.points, std::uint64_t{expected});
    const PointCloud back = readPlyCloud(file);
    QCOMPARE(back.size(), expected);
    QVERIFY(back.hasSource());
    // First points are scan 0 in the map frame = its own sensor frame.
    const PointCloud s0 = seq.load(r.used_indices[0]);
    QVERIFY((back.points[0] - s0.points[0]).norm() < 1e-5);
    QCOMPARE(int(back.source[0]), 0);
    for (const auto& e : std::filesystem::directory_iterator(dir))
      QVERIFY2(e.path().filename().string().find(".tmp-") == std::string::npos, "temp file left");
  }

  void streamingWriterLeavesNothingWithoutCommit() {
    const auto dir = test::scratchDir("mapping_writer");
    PointCloud c;
    for (int i = 0; i < 100; ++i) c.points.push_back({float(i), 0, 1});
    {
      StreamingPlyWriter w(dir / "a.ply");
      w.append(c, Pose::Identity(), 0);
    }  // destroyed without commit (an exception, a cancel)
    QVERIFY(std::filesystem::is_empty(dir));
    StreamingPlyWriter w(dir / "b.ply");
    Pose shift = Pose::Identity();
    shift.translation() = Eigen::Vector3d(0, 2, 0);
    QCOMPARE(w.append(c, Pose::Identity(), 0), std::size_t{100});
    QCOMPARE(w.append(c, shift, 1, PointSource::Lidar, 50.0), std::size_t{50});  // range cut
    w.commit();
    const PointCloud back = readPlyCloud(dir / "b.ply");
    QCOMPARE(back.size(), std::size_t{150});
    QVERIFY((back.points[120] - Eigen::Vector3f(20, 2, 1)).norm() < 1e-6);
  }
};

QTEST_APPLESS_MAIN(TestMapping)
#include "test_mapping.moc"
