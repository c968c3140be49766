// Real scans nobody here made (../shared/data): the Stanford bunny range scans against
// their published registration (bun.conf), and PCL's bun0/bun4 registration pair.
#include <QtTest/QtTest>

#include "core/io/pcd.hpp"
#include "core/io/ply.hpp"
#include "core/registration/icp.hpp"
#include "core/registration/voxel_map.hpp"
#include "core/spatial/kd_tree.hpp"
#include "tests/common/test_support.hpp"
#include "tests/registration/bunny_poses.hpp"

using namespace wl;

namespace {

double rotErrDeg(const Pose& a, const Pose& b) {
  return rotationAngleDeg((a.inverse() * b).linear());
}
double transErrM(const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm();
}

}  // namespace

class TestIcpRealData : public QObject {
  Q_OBJECT
 private slots:
  // Each scan registered to its neighbour around the turntable, starting 3 degrees and
  // 4.7 mm off the published relative pose (plus the two top scans to their closest side
  // scans). Required: within 0.5 degree and 2 mm of bun.conf. The bound, 5 mm,
  // covers the start error at the bunny's ~8 cm radius (3 deg x 8 cm = 4 mm).
  void bunnyPairsMatchPublishedPoses_data() {
    QTest::addColumn<QString>("target");
    QTest::addColumn<QString>("source");
    QTest::addColumn<int>("metric");
    const char* pairs[][2] = {{"bun000.ply", "bun045.ply"},
                              {"bun045.ply", "bun090.ply"},
                              {"bun180.ply", "bun270.ply"},
                              {"bun270.ply", "bun315.ply"},
                              {"bun315.ply", "bun000.ply"}};
    for (const auto& pr : pairs)
      for (int m : {0, 1})
        QTest::newRow(
            qPrintable(QString("%1 -> %2 %3").arg(pr[1], pr[0], m ? "p2plane" : "p2point")))
            << QString(pr[0]) << QString(pr[1]) << m;
  }
  void bunnyPairsMatchPublishedPoses() {
    QFETCH(QString, target);
    QFETCH(QString, source);
    QFETCH(int, metric);
    WL_REQUIRE_DATA("stanford_bunny/data/bun.conf");
    const auto dir = test::dataDir() / "stanford_bunny" / "data";
    const auto poses = bunny::readBunConf(dir / "bun.conf");
    const PointCloud t = readPlyCloud(dir / target.toStdString());
    const PointCloud s = readPlyCloud(dir / source.toStdString());
    const Pose truth = poses.at(target.toStdString()).inverse() * poses.at(source.toStdString());
    const Pose start = truth * poseFromXyzRpyDeg({0.003, -0.002, 0.003}, {1.5, -2.0, 1.5});
    IcpParams p;
    p.metric = static_cast<IcpMetric>(metric);
    p.max_correspondence_m = 0.005;
    p.max_iterations = 100;
    p.convergence_translation_m = 1e-6;
    p.kernel = RobustKernel::Huber;  // the scans' non-overlapping rims
    p.kernel_scale_m = 0.001;
    p.overlap_distance_m = 0.001;
    const IcpResult r = icp(t, s, start, p);
    const double re = rotErrDeg(r.transform, truth), te = transErrM(r.transform, truth);
    qInfo(
        "start %.2f deg %.2f mm -> %.3f deg %.3f mm, %d iterations, rmse %.3f mm, goodness %.3f, "
        "overlap %.3f",
        rotErrDeg(start, truth), transErrM(start, truth) * 1e3, re, te * 1e3, r.iterations,
        r.residual_rmse_m * 1e3, r.goodness, r.overlap);
    QVERIFY(r.converged);
    QVERIFY(re < 0.5);
    QVERIFY(te < 0.002);
  }

  // PCL's own registration pair (two sparse views of the bunny, 361 and 397 points, no
  // published truth): the residual is reported. Bound: the RMSE must fall below the mean
  // nearest-neighbour spacing of the target cloud (measured here, ~6 mm): two samplings of
  // one surface that are aligned leave about half that spacing plus the unmatched rims,
  // while the start (identity) leaves 17 mm. PCL's historical (disabled) expectation for
  // this pair, bun0 -> bun4 rotated by about 28 degrees, is printed for comparison.
  void pclBun0Bun4Residual() {
    WL_REQUIRE_DATA("pcl_testdata/bun0.pcd");
    WL_REQUIRE_DATA("pcl_testdata/bun4.pcd");
    PointCloud t = readPcd(test::dataDir() / "pcl_testdata" / "bun0.pcd");
    const PointCloud s = readPcd(test::dataDir() / "pcl_testdata" / "bun4.pcd");
    IcpParams p;
    p.max_correspondence_m = 0.05;
    p.max_iterations = 100;
    p.convergence_translation_m = 1e-6;
    p.overlap_distance_m = 0.005;
    const IcpResult before = [&] {
      IcpParams q = p;
      q.max_iterations = 1;
      return icp(t, s, Pose::Identity(), q);
    }();
    const IcpResult r = icp(t, s, Pose::Identity(), p);
    qInfo(
        "bun4 -> bun0: %zu / %zu points, rmse %.3f mm (%.3f mm after one step), goodness %.3f, "
        "overlap %.3f, %d iterations, rotation %.2f deg, translation %.1f mm",
        s.size(), t.size(), r.residual_rmse_m * 1e3, before.residual_rmse_m * 1e3, r.goodness,
        r.overlap, r.iterations, rotationAngleDeg(r.transform.linear()),
        r.transform.translation().norm() * 1e3);
    KdTree3f tree(t.points);
    double spacing = 0;
    for (const auto& q : t.points) {
      std::uint32_t idx[2];
      float d2[2];
      QCOMPARE(tree.knn(q, 2, idx, d2), 2);
      spacing += std::sqrt(double(d2[1]));
    }
    spacing /= double(t.size());
    qInfo("target mean nearest-neighbour spacing %.3f mm", spacing * 1e3);
    QVERIFY(r.converged);
    QVERIFY(r.residual_rmse_m < spacing);
    QVERIFY(r.residual_rmse_m < before.residual_rmse_m);
    QVERIFY(r.goodness > 0.9);
  }
};

QTEST_APPLESS_MAIN(TestIcpRealData)
#include "test_icp_real_data.moc"
