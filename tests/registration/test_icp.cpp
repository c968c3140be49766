// ICP against known rigid transforms on synthetic LiDAR-like scans of structured scenes:
// every variant (point-to-point, point-to-plane, Huber, Cauchy; voxel map and k-d tree
// targets) must recover the truth; caps, degeneracy and bad input behave as documented.
#include <QtTest/QtTest>
#include <map>
#include <random>

#include "core/registration/icp.hpp"
#include "core/registration/voxel_grid.hpp"
#include "core/registration/voxel_map.hpp"
#include "tests/common/synthetic_scene.hpp"

using namespace wl;

namespace {

struct Pair {
  PointCloud target, source;  // in their own sensor frames
  Pose truth;                 // source -> target
};

// Two scans of the jetty, the second after moving 0.3 m and turning 5 degrees (plus wave
// roll/pitch), both sub-sampled at cell_m.
Pair jettyPairUncached(double cell_m) {
  const test::Scene scene = test::jettyScene();
  test::SpinningLidar lidar;
  const Pose p1 = poseFromXyzRpyDeg({-3, 7, 3.5}, {1.0, -0.5, 20});
  const Pose delta = poseFromXyzRpyDeg({0.25, 0.15, 0.08}, {0.8, 0.6, 5});
  const Pose p2 = p1 * delta;
  Pair out;
  out.target = voxelDownsample(test::spinningScan(scene, p1, lidar, 1u), cell_m);
  out.source = voxelDownsample(test::spinningScan(scene, p2, lidar, 2u), cell_m);
  out.truth = delta;
  return out;
}

// Ray casting 115k rays costs a moment: each sub-sampling is made once per test binary.
const Pair& jettyPair(double cell_m) {
  static std::map<double, Pair> cache;
  auto it = cache.find(cell_m);
  if (it == cache.end()) it = cache.emplace(cell_m, jettyPairUncached(cell_m)).first;
  return it->second;
}

double rotErrDeg(const Pose& a, const Pose& b) {
  return rotationAngleDeg((a.inverse() * b).linear());
}
double transErrM(const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm();
}

IcpParams defaultParams() {
  IcpParams p;
  p.max_correspondence_m = 1.0;
  p.max_iterations = 100;
  return p;
}

}  // namespace

class TestIcp : public QObject {
  Q_OBJECT
 private slots:
  // The same points moved by a known transform: the solvers must land on the truth to
  // float precision (1e-4 m / 1e-3 deg: float coordinates of ~40 m carry ~4e-6 m).
  // Point-to-plane from 0.3 m / 5 degrees. Point-to-point only from a small rotation: on a
  // cloud sub-sampled at 0.3 m a rotation of 0.5 degrees already moves far points (40 m)
  // by more than half the point spacing, and Eq. (1)'s nearest-point correspondences then
  // have a biased fixed point (0.26 degrees here, whatever the bound: a property of
  // point-to-point ICP on sparse clouds, which PCL's ICP shares; see docs/registration.md).
  void recoversExactCopy_data() {
    QTest::addColumn<int>("metric");
    QTest::addColumn<double>("yaw_deg");
    QTest::newRow("p2plane 0.3 m 5 deg") << 1 << 5.0;
    QTest::newRow("p2point 0.3 m 0.1 deg") << 0 << 0.1;
  }
  void recoversExactCopy() {
    QFETCH(int, metric);
    QFETCH(double, yaw_deg);
    const Pair& pr = jettyPair(0.30);
    const Pose truth = poseFromXyzRpyDeg({0.3, -0.1, 0.05}, {yaw_deg / 10, -yaw_deg / 5, yaw_deg});
    PointCloud moved;
    for (const auto& q : pr.target.points)
      moved.points.push_back((truth.inverse() * q.cast<double>()).cast<float>());
    IcpParams p = defaultParams();
    p.metric = static_cast<IcpMetric>(metric);
    const IcpResult r = icp(pr.target, moved, Pose::Identity(), p);
    qInfo("%d iterations, translation error %.2e m, rotation error %.2e deg, rmse %.2e",
          r.iterations, transErrM(r.transform, truth), rotErrDeg(r.transform, truth),
          r.residual_rmse_m);
    QVERIFY(r.converged);
    QVERIFY(transErrM(r.transform, truth) < 1e-4);
    QVERIFY(rotErrDeg(r.transform, truth) < 1e-3);
    QVERIFY(r.goodness > 0.999);
    QVERIFY(r.residual_rmse_m < 1e-4);
  }

  // Independently sampled scans (different rays, 1 cm range noise, sub-sampled at s) of
  // a 0.3 m / 5 degree motion. Bounds: point-to-plane within 3 cm and 0.2 degree (measured
  // 0.1-0.6 cm; 0.005-0.01 degree with the k-d tree's per-point normals, 0.02-0.09 degree
  // with the voxel map's per-voxel normals), point-to-point within 5 cm and 0.25 degree
  // (measured 1.5-3.1 cm, 0.15-0.17 degree: the sampling bias explained above). A wrong Jacobian,
  // frame or solver misses these by far (identity is off by 30 cm and 5 degrees).
  void recoversKnownMotion_data() {
    QTest::addColumn<double>("cell");
    QTest::addColumn<int>("metric");
    QTest::addColumn<int>("kernel");
    QTest::addColumn<bool>("map_target");
    for (double cell : {0.18, 0.30})
      for (bool map : {true, false})
        for (int m : {0, 1})
          for (int k : {0, 1, 2}) {
            if (m == 0 && k == 2) continue;  // Cauchy needs the small residuals of point-to-plane
            QTest::newRow(qPrintable(QString("s=%1 %2 %3 %4")
                                         .arg(cell)
                                         .arg(map ? "map" : "kdtree")
                                         .arg(m ? "p2plane" : "p2point")
                                         .arg(k == 0   ? "L2"
                                              : k == 1 ? "Huber"
                                                       : "Cauchy")))
                << cell << m << k << map;
          }
  }
  void recoversKnownMotion() {
    QFETCH(double, cell);
    QFETCH(int, metric);
    QFETCH(int, kernel);
    QFETCH(bool, map_target);
    const Pair& pr = jettyPair(cell);
    IcpParams p = defaultParams();
    p.metric = static_cast<IcpMetric>(metric);
    p.kernel = static_cast<RobustKernel>(kernel);
    // Kernel scale: above the residual the sampling leaves (point-to-point: ~cell size;
    // point-to-plane: noise and normal error, ~cell/2).
    p.kernel_scale_m = metric == 0 ? cell : cell / 2;
    IcpResult r;
    if (map_target) {
      // Map voxels of 0.6 m (2-3 cells): the voxel normals span several LiDAR rings yet
      // stay local (measured best of 0.5/0.6/1.0/1.5 m).
      VoxelMap map(0.6, 20);
      map.insert(pr.target, Pose::Identity());
      r = icp(map, pr.source, Pose::Identity(), p);
    } else {
      r = icp(pr.target, pr.source, Pose::Identity(), p);
    }
    const double te = transErrM(r.transform, pr.truth), re = rotErrDeg(r.transform, pr.truth);
    qInfo(
        "translation error %.4f m, rotation error %.4f deg, %d iterations, rmse %.4f m, goodness "
        "%.3f, overlap %.3f, degeneracy %.4f",
        te, re, r.iterations, r.residual_rmse_m, r.goodness, r.overlap, r.degeneracy);
    QVERIFY(r.converged);
    QVERIFY(te < (metric == 0 ? 0.05 : 0.03));
    QVERIFY(re < (metric == 0 ? 0.25 : 0.2));
    QVERIFY(r.goodness > 0.9);  // the scans overlap almost completely
  }

  // 1/7 of the points duplicated 0.3-0.9 m above the structure (within the bound): robust
  // kernels at least halve L2's error (measured: L2 8.3 cm, Huber 2.9 cm, Cauchy 1.2 cm;
  // without outliers 0.5 cm). Cauchy, which redescends, must stay within 2 cm.
  void robustKernelsRejectOutliers() {
    Pair pr = jettyPair(0.30);  // a copy: outliers are added
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> off(0.3f, 0.9f);
    const std::size_t n = pr.source.size();
    for (std::size_t i = 0; i < n; i += 7)
      pr.source.points.push_back(pr.source.points[i] + Eigen::Vector3f(0, 0, off(rng)));
    double err_l2 = 0;
    for (RobustKernel k : {RobustKernel::None, RobustKernel::Huber, RobustKernel::Cauchy}) {
      IcpParams p = defaultParams();
      p.metric = IcpMetric::PointToPlane;
      p.kernel = k;
      p.kernel_scale_m = 0.15;
      const IcpResult r = icp(pr.target, pr.source, Pose::Identity(), p);
      const double te = transErrM(r.transform, pr.truth), re = rotErrDeg(r.transform, pr.truth);
      qInfo("kernel %d: translation error %.4f m, rotation error %.4f deg", int(k), te, re);
      if (k == RobustKernel::None) {
        err_l2 = te;
        continue;
      }
      QVERIFY(r.converged);
      QVERIFY(te < err_l2 / 2);
      QVERIFY(re < 0.1);
      if (k == RobustKernel::Cauchy) QVERIFY(te < 0.02);
    }
  }

  void iterationCapRespected() {
    const Pair& pr = jettyPair(0.30);
    IcpParams p = defaultParams();
    p.max_iterations = 3;
    const IcpResult r = icp(pr.target, pr.source, Pose::Identity(), p);
    QCOMPARE(r.iterations, 3);
    QVERIFY(!r.converged);  // 5 degrees are not solved to 1e-3 deg steps in 3 iterations
    p.max_iterations = 100;
    const IcpResult full = icp(pr.target, pr.source, Pose::Identity(), p);
    QVERIFY(full.converged);
    QVERIFY(full.iterations > 3 && full.iterations < 100);
    // A looser convergence test stops earlier.
    p.convergence_translation_m = 1e-2;
    p.convergence_rotation_deg = 0.1;
    const IcpResult loose = icp(pr.target, pr.source, Pose::Identity(), p);
    QVERIFY(loose.converged);
    QVERIFY(loose.iterations < full.iterations);
  }

  // A corridor constrains nothing along its axis: the degeneracy indicator (smallest /
  // largest eigenvalue of sum n n^T over the correspondences) must say so and point along
  // the axis, and must not for the jetty. Measured: corridor 0.003-0.014 (what remains
  // comes from PCA normal errors of ~5 degrees on ring-sampled walls), jetty 0.09.
  void degeneracyFlagsCorridor() {
    test::SpinningLidar lidar;
    const test::Scene corridor = test::corridorScene();
    const Pose p1 = poseFromXyzRpyDeg({0, 0, 1}, {0, 0, 0});
    const Pose delta = poseFromXyzRpyDeg({0.1, 0.02, 0}, {0, 0, 1});
    const PointCloud a = voxelDownsample(test::spinningScan(corridor, p1, lidar, 3u), 0.18);
    const PointCloud b = voxelDownsample(test::spinningScan(corridor, p1 * delta, lidar, 4u), 0.18);
    IcpParams p = defaultParams();
    const IcpResult rc = icp(a, b, Pose::Identity(), p);
    const Pair& pr = jettyPair(0.18);
    const IcpResult rj = icp(pr.target, pr.source, Pose::Identity(), p);
    VoxelMap map(1.0, 20);
    map.insert(a, Pose::Identity());
    const IcpResult rm = icp(map, b, Pose::Identity(), p);
    qInfo("degeneracy corridor %.2e (map %.2e), jetty %.2e; 6-DoF: corridor %.2e, jetty %.2e",
          rc.degeneracy, rm.degeneracy, rj.degeneracy, rc.degeneracy_6dof, rj.degeneracy_6dof);
    QVERIFY(rc.degeneracy < 0.03);
    QVERIFY(rm.degeneracy < 0.03);
    QVERIFY(rj.degeneracy > 0.05);
    QVERIFY(std::abs(rc.degenerate_axis.x()) > 0.95);  // the corridor's axis
    QVERIFY(std::abs(rm.degenerate_axis.x()) > 0.95);
  }

  void badInputGivesNonConverged() {
    const Pair& pr = jettyPair(0.30);
    const IcpParams p = defaultParams();
    PointCloud empty, tiny, nans;
    tiny.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int i = 0; i < 100; ++i) nans.points.push_back({nan, float(i), 0});
    VoxelMap empty_map(1.0);
    VoxelMap map(1.0);
    map.insert(pr.target, Pose::Identity());
    QVERIFY(!icp(pr.target, empty, Pose::Identity(), p).converged);
    QVERIFY(!icp(empty, pr.source, Pose::Identity(), p).converged);
    QVERIFY(!icp(pr.target, tiny, Pose::Identity(), p).converged);
    QVERIFY(!icp(tiny, pr.source, Pose::Identity(), p).converged);
    QVERIFY(!icp(pr.target, nans, Pose::Identity(), p).converged);
    QVERIFY(!icp(nans, pr.source, Pose::Identity(), p).converged);
    QVERIFY(!icp(empty_map, pr.source, Pose::Identity(), p).converged);
    QVERIFY(!icp(map, nans, Pose::Identity(), p).converged);
    // Far away: no correspondence within the bound.
    QVERIFY(!icp(map, pr.source, poseFromXyzRpyDeg({500, 0, 0}, {0, 0, 0}), p).converged);
    // A few NaNs among good points are skipped, the rest registers.
    PointCloud mixed = pr.source;
    for (std::size_t i = 0; i < mixed.size(); i += 50) mixed.points[i].y() = nan;
    IcpParams pl = p;
    pl.metric = IcpMetric::PointToPlane;
    const IcpResult r = icp(map, mixed, Pose::Identity(), pl);
    QVERIFY(r.converged);
    QVERIFY(transErrM(r.transform, pr.truth) < 0.03);
    // NaN initial pose or zero bound: no crash, not converged.
    Pose bad = Pose::Identity();
    bad.translation().x() = nan;
    QVERIFY(!icp(map, pr.source, bad, p).converged);
    IcpParams zero = p;
    zero.max_correspondence_m = 0;
    QVERIFY(!icp(map, pr.source, Pose::Identity(), zero).converged);
  }
};

QTEST_APPLESS_MAIN(TestIcp)
#include "test_icp.moc"
