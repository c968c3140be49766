// Trajectory metrics on trajectories with known errors (docs/metrics.md).
#include <QtTest/QtTest>
#include <cmath>

#include "core/eval/relative_pose_error.hpp"
#include "core/eval/trajectory_error.hpp"

using namespace wl;

namespace {

// A kayak-like path: a 20 m radius arc at 0.1 s steps, with roll/pitch wobble and heave.
Trajectory wavyArc(int n) {
  Trajectory t;
  for (int k = 0; k < n; ++k) {
    const double s = 0.05 * k;  // rad along the arc
    const Eigen::Vector3d p(20 * std::sin(s), 20 * (1 - std::cos(s)), 0.3 * std::sin(1.7 * k));
    const Eigen::Vector3d rpy(5 * std::sin(0.9 * k), 3 * std::cos(1.3 * k), s * 180 / M_PI);
    t.push_back({0.1 * k, poseFromXyzRpyDeg(p, rpy)});
  }
  return t;
}

Trajectory applyLeft(const Trajectory& in, const Pose& g, std::size_t from = 0) {
  Trajectory out = in;
  for (std::size_t k = from; k < out.size(); ++k) out[k].pose = g * out[k].pose;
  return out;
}

}  // namespace

class TestTrajectoryError : public QObject {
  Q_OBJECT
 private slots:
  // Against itself, and in any other map frame (a global rigid change of frame is what
  // the first-pose alignment removes), every error is zero to rounding (1e-9 m).
  void selfIsZero() {
    const Trajectory truth = wavyArc(200);
    const Pose g = poseFromXyzRpyDeg({5, -3, 2}, {10, -20, 130});
    for (const Trajectory& result : {truth, applyLeft(truth, g)}) {
      const TrajectoryError e = computeTrajectoryError(result, truth);
      QCOMPARE(e.poses.size(), truth.size());
      QCOMPARE(e.poses.unmatched, std::size_t(0));
      QVERIFY(e.ate.rmse_m < 1e-9);
      QVERIFY(e.ate.max_m < 1e-9);
      QVERIFY(e.ate_best_fit.rmse_m < 1e-9);
      const RelativePoseError r =
          computeRelativePoseError(e.poses, truthPathDistances(truth, e.poses));
      QVERIFY(r.valid());
      QVERIFY(r.trans_pct < 1e-8);
      QVERIFY(r.rot_deg_per_m < 1e-6);
    }
  }

  // A constant offset o after the first pose: the first error is 0, every other |o|, so
  // RMSE = |o| sqrt((N-1)/N); the same in a rotated map frame.
  void constantOffsetAfterFirstPose() {
    const Trajectory truth = wavyArc(101);
    const Eigen::Vector3d o(0.3, -0.4, 0.12);
    Pose shift = Pose::Identity();
    shift.translation() = o;
    const Pose g = poseFromXyzRpyDeg({1, 2, 3}, {0, 0, 77});
    const Trajectory result = applyLeft(applyLeft(truth, shift, 1), g);
    const TrajectoryError e = computeTrajectoryError(result, truth);
    const double n = double(truth.size());
    QVERIFY(std::abs(e.ate.rmse_m - o.norm() * std::sqrt((n - 1) / n)) < 1e-9);
    QVERIFY(std::abs(e.ate.max_m - o.norm()) < 1e-9);
    QVERIFY(std::abs(e.ate.median_m - o.norm()) < 1e-9);
    QVERIFY(e.ate_m.front() < 1e-9);
    // Percent of the truth path length (sum of the 100 steps of this trajectory).
    const double len = pathLength(truth);
    QVERIFY(std::abs(e.truth_path_length_m - len) < 1e-9);
    QVERIFY(std::abs(e.ate.rmse_pct - 100 * e.ate.rmse_m / len) < 1e-9);
    // The best fit spreads the offset over all poses: never worse than first-pose.
    QVERIFY(e.ate_best_fit.rmse_m <= e.ate.rmse_m + 1e-12);
  }

  // An error in the first pose only: first-pose alignment carries it into every other
  // pose (ATE |o| for k >= 1), the Umeyama best fit nearly ignores it (one outlier of N:
  // its residual is spread over N poses, RMSE about |o| / sqrt(N) = 0.05 m here).
  void firstPoseErrorVersusBestFit() {
    const Trajectory truth = wavyArc(100);
    Trajectory result = truth;
    result.front().pose.translation() += Eigen::Vector3d(0.5, 0, 0);
    const TrajectoryError e = computeTrajectoryError(result, truth);
    QVERIFY(std::abs(e.ate.median_m - 0.5) < 1e-9);
    QVERIFY(e.ate_best_fit.rmse_m < 0.06);
  }

  // A rotation by theta about the vertical through the first position, after the first
  // pose: pose k errs by 2 sin(theta/2) * rho_k, rho_k its horizontal distance from there.
  void rotationAfterFirstPose() {
    const Trajectory truth = wavyArc(80);
    const double theta_deg = 2.0;
    const Eigen::Vector3d c = truth.front().pose.translation();
    Pose rot = Pose::Identity();
    rot.linear() =
        Eigen::AngleAxisd(theta_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    Pose about_c = Pose::Identity();
    about_c.translation() = c;
    const Trajectory result = applyLeft(truth, about_c * rot * about_c.inverse(), 1);
    const TrajectoryError e = computeTrajectoryError(result, truth);
    double sq = 0;
    for (std::size_t k = 0; k < truth.size(); ++k) {
      const double rho = (truth[k].pose.translation() - c).head<2>().norm();
      const double expected = k == 0 ? 0.0 : 2 * std::sin(theta_deg * M_PI / 360) * rho;
      QVERIFY2(std::abs(e.ate_m[k] - expected) < 1e-9, qPrintable(QString("pose %1").arg(k)));
      sq += expected * expected;
    }
    QVERIFY(std::abs(e.ate.rmse_m - std::sqrt(sq / double(truth.size()))) < 1e-9);
  }

  // Result poses between truth samples are compared with the interpolated truth; poses
  // outside the truth's span or across a gap (here: longer than 2 s) are counted as
  // unmatched, not guessed.
  void associationByInterpolation() {
    TrajectoryErrorParams p;
    p.max_truth_gap_s = 2.0;
    Trajectory truth;
    for (int k = 0; k <= 10; ++k)
      truth.push_back({double(k), poseFromXyzRpyDeg({double(k), 0, 0}, {0, 0, 0})});
    truth.push_back({20.0, poseFromXyzRpyDeg({20, 0, 0}, {0, 0, 0})});  // 10 s gap
    Trajectory result;
    for (double t : {0.0, 2.5, 7.25, 10.0, 15.0, 25.0})
      result.push_back({t, poseFromXyzRpyDeg({t, 0, 0}, {0, 0, 0})});
    const AssociatedPoses a = associateByTime(result, truth, p);
    QCOMPARE(a.size(), std::size_t(4));  // 15 s lies in the gap, 25 s after the end
    QCOMPARE(a.unmatched, std::size_t(2));
    QVERIFY(std::abs(a.truth[2].translation().x() - 7.25) < 1e-12);
    QVERIFY(computeTrajectoryError(result, truth, p).ate.rmse_m < 1e-12);
    // With the default gap (0.5 s, for 10 Hz truth) the poses between 1 s samples are not matched.
    QCOMPARE(associateByTime(result, truth).size(), std::size_t(2));
    // Path length from the full-rate truth, independent of the result's pose rate.
    QVERIFY(std::abs(truthPathLength(truth, 2.5, 7.25) - 4.75) < 1e-12);
  }

  // RPE over 10 m on a straight 1 m-step line: a 1 % scale error gives 1 % translation
  // error and no rotation; a drift of 0.01 deg per metre about the direction of travel
  // gives 0.01 deg/m and no translation error. 31 poses = 21 segment starts.
  void rpeKnownDrift() {
    Trajectory truth, scaled, rolled;
    for (int k = 0; k <= 30; ++k) {
      truth.push_back({double(k), poseFromXyzRpyDeg({double(k), 0, 0}, {0, 0, 0})});
      scaled.push_back({double(k), poseFromXyzRpyDeg({1.01 * k, 0, 0}, {0, 0, 0})});
      rolled.push_back({double(k), poseFromXyzRpyDeg({double(k), 0, 0}, {0.01 * k, 0, 0})});
    }
    for (int which = 0; which < 2; ++which) {
      const Trajectory& result = which == 0 ? scaled : rolled;
      const TrajectoryError e = computeTrajectoryError(result, truth);
      const RelativePoseError r =
          computeRelativePoseError(e.poses, truthPathDistances(truth, e.poses));
      QCOMPARE(r.segments, std::size_t(21));
      QVERIFY(std::abs(r.trans_pct - (which == 0 ? 1.0 : 0.0)) < 1e-9);
      QVERIFY(std::abs(r.rot_deg_per_m - (which == 0 ? 0.0 : 0.01)) < 1e-9);
    }
    // Shorter than one segment: no figure at all (metrics.json writes null).
    Trajectory short_truth(truth.begin(), truth.begin() + 5);
    const TrajectoryError e = computeTrajectoryError(short_truth, short_truth);
    QVERIFY(!computeRelativePoseError(e.poses, truthPathDistances(short_truth, e.poses)).valid());
  }
};

QTEST_APPLESS_MAIN(TestTrajectoryError)
#include "test_trajectory_error.moc"
