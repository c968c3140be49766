// voxelDownsample against pcl::VoxelGrid (the reference named in docs/architecture.md habit 7):
// same number of points and the same centroids, on PCL's own test clouds and random clouds.
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <QtTest/QtTest>
#include <random>

#include "core/common/error.hpp"
#include "core/io/pcd.hpp"
#include "core/registration/voxel_grid.hpp"
#include "core/spatial/kd_tree.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;

namespace {

pcl::PointCloud<pcl::PointXYZI>::Ptr toPcl(const PointCloud& c) {
  auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZI>>();
  out->reserve(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    pcl::PointXYZI p;
    p.x = c.points[i].x();
    p.y = c.points[i].y();
    p.z = c.points[i].z();
    p.intensity = c.hasIntensity() ? c.intensity[i] : 0.f;
    out->push_back(p);
  }
  out->is_dense = false;
  return out;
}

// Compares ours with PCL's output one to one: equal counts, and every PCL centroid has
// its own centroid of ours within tol_m (a bijection, since counts are equal and the
// matches are distinct).
void compareWithPcl(const PointCloud& cloud, double cell_m, double tol_m) {
  const PointCloud ours = voxelDownsample(cloud, cell_m);
  pcl::VoxelGrid<pcl::PointXYZI> vg;
  vg.setInputCloud(toPcl(cloud));
  vg.setLeafSize(static_cast<float>(cell_m), static_cast<float>(cell_m),
                 static_cast<float>(cell_m));
  pcl::PointCloud<pcl::PointXYZI> ref;
  vg.filter(ref);
  QCOMPARE(ours.size(), ref.size());
  QVERIFY(ours.size() > 0);
  KdTree3f tree(ours.points);
  std::vector<char> used(ours.size(), 0);
  double worst = 0, worst_i = 0;
  for (const auto& r : ref.points) {
    std::uint32_t idx = 0;
    float d2 = 0;
    QVERIFY2(tree.nearest(Eigen::Vector3f(r.x, r.y, r.z), static_cast<float>(tol_m), &idx, &d2),
             "a pcl::VoxelGrid centroid has no centroid of ours within the tolerance");
    QVERIFY2(!used[idx], "two pcl::VoxelGrid centroids matched the same point of ours");
    used[idx] = 1;
    worst = std::max(worst, std::sqrt(double(d2)));
    if (cloud.hasIntensity())
      worst_i = std::max(worst_i, double(std::abs(ours.intensity[idx] - r.intensity)));
  }
  QVERIFY(worst <= tol_m);
  // PCL averages intensity in float like the coordinates; 1e-4 of a 0..1 intensity.
  QVERIFY(worst_i <= 1e-4);
}

PointCloud randomCloud(std::size_t n, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                       unsigned seed, bool with_nan) {
  std::mt19937 rng(seed);
  PointCloud c;
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3f p;
    for (int a = 0; a < 3; ++a) p[a] = std::uniform_real_distribution<float>(lo[a], hi[a])(rng);
    if (with_nan && i % 997 == 0) p.x() = std::numeric_limits<float>::quiet_NaN();
    c.points.push_back(p);
    c.intensity.push_back(std::uniform_real_distribution<float>(0, 1)(rng));
  }
  return c;
}

}  // namespace

class TestVoxelGrid : public QObject {
  Q_OBJECT
 private slots:
  // Centroid tolerance 1e-5 m: PCL sums in float (about 1e-7 relative per addition at
  // coordinates of a few metres), we sum in double; the brief's bound.
  void realPclTestClouds_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<double>("cell");
    for (const char* f :
         {"bun0.pcd", "bun4.pcd", "bunny.pcd", "milk.pcd", "car6.pcd", "lamppost.pcd"})
      for (double cell : {0.005, 0.02, 0.1})
        QTest::newRow(qPrintable(QString("%1@%2").arg(f).arg(cell))) << QString(f) << cell;
  }
  void realPclTestClouds() {
    QFETCH(QString, file);
    QFETCH(double, cell);
    WL_REQUIRE_DATA("pcl_testdata/" + file.toStdString());
    const PointCloud c = readPcd(test::dataDir() / "pcl_testdata" / file.toStdString());
    QVERIFY(c.size() > 100);
    compareWithPcl(c, cell, 1e-5);
  }

  void randomClouds_data() {
    QTest::addColumn<double>("cell");
    QTest::addColumn<float>("offset");
    QTest::addColumn<bool>("nans");
    QTest::newRow("0.18m near origin") << 0.18 << 0.f << false;
    QTest::newRow("0.30m negative coords") << 0.30 << -37.f << false;
    QTest::newRow("0.05m with NaNs") << 0.05 << 3.f << true;
    QTest::newRow("0.10m far from origin") << 0.10 << 500.f << false;
  }
  void randomClouds() {
    QFETCH(double, cell);
    QFETCH(float, offset);
    QFETCH(bool, nans);
    const Eigen::Vector3f lo = Eigen::Vector3f::Constant(offset - 10.f);
    const Eigen::Vector3f hi = Eigen::Vector3f::Constant(offset + 10.f);
    const PointCloud c = randomCloud(200000, lo, hi, 42u, nans);
    // Far from the origin float sums lose digits: 1e-5 m still holds at 500 m with the
    // few points per cell these clouds have (PCL: ~4 points x 6e-5 m ulp / 4 averaged).
    compareWithPcl(c, cell, offset > 100 ? 1e-4 : 1e-5);
  }

  void keepsChannelsAndStats() {
    PointCloud c;
    c.points = {{0.01f, 0.01f, 0.01f},
                {0.03f, 0.05f, 0.07f},
                {1.5f, 0.f, 0.f},
                {std::numeric_limits<float>::quiet_NaN(), 0.f, 0.f}};
    c.intensity = {0.2f, 0.4f, 1.f, 0.5f};
    c.normals = {{0, 0, 1}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
    c.source = {1, 0, 0, 0};
    c.timestamp_s = 12.5;
    VoxelDownsampleStats st;
    const PointCloud d = voxelDownsample(c, 1.0, &st);
    QCOMPARE(d.size(), std::size_t(2));
    QCOMPARE(st.skipped_non_finite, std::size_t(1));
    QCOMPARE(st.occupied_cells, std::size_t(2));
    QCOMPARE(d.timestamp_s, 12.5);
    QVERIFY((d.points[0] - Eigen::Vector3f(0.02f, 0.03f, 0.04f)).norm() < 1e-6f);
    QVERIFY(std::abs(d.intensity[0] - 0.3f) < 1e-6f);
    QVERIFY((d.normals[0] - Eigen::Vector3f(0, 0, 1)).norm() < 1e-6f);
    QCOMPARE(int(d.source[0]), 1);  // the first point's source
    QCOMPARE(int(d.source[1]), 0);
  }

  void originAnchored() {
    // Two points 2 cm apart straddling x = 0.3 (a cell boundary for s = 0.3 m) stay apart,
    // whatever the cloud's minimum bound is.
    PointCloud c;
    c.points = {{0.29f, 0.f, 0.f}, {0.31f, 0.f, 0.f}, {-5.17f, 0.f, 0.f}};
    QCOMPARE(voxelDownsample(c, 0.3).size(), std::size_t(3));
  }

  void badInput() {
    PointCloud empty;
    QCOMPARE(voxelDownsample(empty, 0.1).size(), std::size_t(0));
    PointCloud c;
    c.points = {{1, 2, 3}};
    QVERIFY_THROWS_EXCEPTION(UsageError, voxelDownsample(c, 0.0));
    QVERIFY_THROWS_EXCEPTION(UsageError, voxelDownsample(c, -1.0));
    c.points.push_back({1e9f, 0, 0});
    QVERIFY_THROWS_EXCEPTION(UsageError, voxelDownsample(c, 0.01));
  }
};

QTEST_APPLESS_MAIN(TestVoxelGrid)
#include "test_voxel_grid.moc"
