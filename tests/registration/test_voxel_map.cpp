// VoxelMap: nearest-neighbour queries against brute force over the stored points, the
// per-voxel cap, insertion with a pose, removeFarFrom and pointCloud().
#include <QtTest/QtTest>
#include <random>

#include "core/common/error.hpp"
#include "core/registration/voxel_map.hpp"

using namespace wl;

namespace {

PointCloud randomCloud(std::size_t n, float half, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-half, half);
  PointCloud c;
  for (std::size_t i = 0; i < n; ++i) c.points.push_back({u(rng), u(rng), u(rng)});
  return c;
}

}  // namespace

class TestVoxelMap : public QObject {
  Q_OBJECT
 private slots:
  // The query must be exact (not approximate) for radii below and above the voxel size.
  void nearestIsExact_data() {
    QTest::addColumn<double>("voxel");
    QTest::addColumn<float>("radius");
    QTest::newRow("r < voxel") << 0.5 << 0.3f;
    QTest::newRow("r = voxel") << 0.5 << 0.5f;
    QTest::newRow("r = 2.6 voxels") << 0.5 << 1.3f;
  }
  void nearestIsExact() {
    QFETCH(double, voxel);
    QFETCH(float, radius);
    VoxelMap map(voxel, 5);
    map.insert(randomCloud(5000, 5.f, 1u), Pose::Identity());
    const PointCloud stored = map.pointCloud();
    QCOMPARE(stored.size(), map.size());
    const PointCloud queries = randomCloud(2000, 6.f, 2u);
    int found_count = 0;
    for (const Eigen::Vector3f& q : queries.points) {
      float best = radius * radius;
      bool any = false;
      for (const Eigen::Vector3f& p : stored.points) {
        const float d2 = (p - q).squaredNorm();
        if (d2 <= best) {
          best = d2;
          any = true;
        }
      }
      VoxelMap::Neighbour nb;
      const bool found = map.nearest(q, radius, &nb);
      QCOMPARE(found, any);
      if (found) {
        QCOMPARE(nb.distance2, best);
        ++found_count;
      }
    }
    QVERIFY(found_count > 100);  // the test exercised the found branch
  }

  void capsPointsPerVoxel() {
    VoxelMap map(1.0, 3);
    std::vector<Eigen::Vector3f> pts(10, Eigen::Vector3f(0.5f, 0.5f, 0.5f));
    pts.push_back({1.5f, 0.5f, 0.5f});
    map.insertPoints(pts);
    QCOMPARE(map.voxelCount(), std::size_t(2));
    QCOMPARE(map.size(), std::size_t(4));
  }

  void insertTransformsAndRemoveFar() {
    VoxelMap map(1.0, 20);
    PointCloud c;
    c.points = {{0, 0, 0}, {10, 0, 0}, {std::numeric_limits<float>::quiet_NaN(), 0, 0}};
    map.insert(c, poseFromXyzRpyDeg({100, 0, 0}, {0, 0, 90}));
    QCOMPARE(map.size(), std::size_t(2));
    VoxelMap::Neighbour nb;
    QVERIFY(map.nearest({100.1f, 10.f, 0.f}, 0.5f, &nb));  // (10,0,0) rotated 90 deg -> (0,10,0)
    QVERIFY((nb.point - Eigen::Vector3f(100, 10, 0)).norm() < 1e-4f);
    map.removeFarFrom({100, 0, 0}, 5.0);
    QCOMPARE(map.size(), std::size_t(1));
    QVERIFY(!map.nearest({100.f, 10.f, 0.f}, 0.9f, &nb));
    QVERIFY(map.nearest({100.f, 0.f, 0.f}, 0.1f, &nb));
    // Re-inserting after a removal still finds everything (the hash was rebuilt).
    map.insert(randomCloud(3000, 4.f, 9u), Pose::Identity());
    const PointCloud all = map.pointCloud();
    for (std::size_t i = 0; i < all.size(); i += 37)
      QVERIFY(map.nearest(all.points[i], 1e-3f, &nb));
    map.clear();
    QVERIFY(map.empty());
    QVERIFY(!map.nearest({0, 0, 0}, 1.f, &nb));
  }

  void badParameters() {
    QVERIFY_THROWS_EXCEPTION(UsageError, VoxelMap(0.0));
    QVERIFY_THROWS_EXCEPTION(UsageError, VoxelMap(1.0, 0));
  }
};

QTEST_APPLESS_MAIN(TestVoxelMap)
#include "test_voxel_map.moc"
