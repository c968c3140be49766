// VoxelMap::within against brute force over the same points, and NearestCache (the ICP's
// reuse of earlier matches) against the targets' own nearest() on queries that move as ICP
// iterations move them: the cache must return the very same point, not merely a close one.
// (The point indices themselves: tests/spatial/test_point_index.cpp.)
#include <QtTest/QtTest>
#include <algorithm>
#include <cmath>
#include <random>

#include "core/registration/icp.hpp"
#include "core/registration/nearest_cache.hpp"
#include "core/registration/voxel_map.hpp"
#include "tests/common/scene_points.hpp"

using namespace wl;

class TestNearestCache : public QObject {
  Q_OBJECT
 private slots:
  void voxelMapWithinIsExact() {
    VoxelMap map(0.5, 6);
    PointCloud c;
    c.points = test::sceneCloud(6000, 3u);
    map.insert(c, Pose::Identity());
    const PointCloud stored = map.pointCloud();
    for (const Eigen::Vector3f& q : test::queryPoints(800, 4u)) {
      for (float r : {0.1f, 0.4f, 0.9f}) {
        std::size_t expect = 0;
        for (const Eigen::Vector3f& p : stored.points) expect += (p - q).squaredNorm() <= r * r;
        VoxelMap::Neighbour nb[40];
        const int n = map.within(q, r, nb, 40);
        if (expect > 40) {
          QCOMPARE(n, 41);
          continue;
        }
        QCOMPARE(n, static_cast<int>(expect));
        for (int k = 0; k < n; ++k) {
          QVERIFY(nb[k].distance2 <= r * r);
          int cnt = 0;
          const Eigen::Vector3f* vp = map.voxelPoints(nb[k].voxel, &cnt);
          QVERIFY(std::find(vp, vp + cnt, nb[k].point) != vp + cnt);  // the right voxel
        }
      }
    }
  }

  // Queries that converge like ICP iterations (large steps first, then ever smaller), from
  // far off the surface and close to it: the cache returns what the target returns.
  void nearestCacheMatchesTarget() {
    PointCloud c;
    c.points = test::sceneCloud(8000, 5u);
    VoxelMap map(1.0, 20);
    map.insert(c, Pose::Identity());
    const IcpCloudTarget cloud_target(c, 10, false);
    const auto start = test::queryPoints(3000, 6u);
    std::mt19937 rng(7);
    std::normal_distribution<float> step(0.f, 1.f);
    for (float bound : {0.5f, 2.f}) {
      NearestCache map_cache(start.size()), cloud_cache(start.size());
      std::vector<Eigen::Vector3f> q = start;
      std::size_t checked = 0;
      for (int it = 0; it < 30; ++it) {
        const float scale = 0.3f * std::pow(0.6f, static_cast<float>(it));
        for (std::size_t i = 0; i < q.size(); ++i) {
          q[i] += scale * Eigen::Vector3f(step(rng), step(rng), step(rng));
          VoxelMap::Neighbour nb;
          const bool want = map.nearest(q[i], bound, &nb);
          Eigen::Vector3f pt;
          std::uint32_t id = 0;
          struct MapAdaptor {
            const VoxelMap& m;
            bool nearest(const Eigen::Vector3f& x, float r, Eigen::Vector3f* p,
                         std::uint32_t* v) const {
              VoxelMap::Neighbour n;
              if (!m.nearest(x, r, &n)) return false;
              *p = n.point;
              *v = n.voxel;
              return true;
            }
            int within(const Eigen::Vector3f& x, float r, Eigen::Vector3f* p, std::uint32_t* v,
                       int cap) const {
              VoxelMap::Neighbour n[NearestCache::kCapacity];
              const int k = m.within(x, r, n, std::min(cap, NearestCache::kCapacity));
              for (int j = 0; j < std::min(k, cap); ++j) {
                p[j] = n[j].point;
                v[j] = n[j].voxel;
              }
              return k;
            }
          } adaptor{map};
          const bool got = map_cache.nearest(adaptor, i, q[i], bound, &pt, &id);
          QCOMPARE(got, want);
          if (got) {
            QCOMPARE(pt, nb.point);
            QCOMPARE(id, nb.voxel);
          }
          Eigen::Vector3f pt2, pt3;
          std::uint32_t id2 = 0, id3 = 0;
          const bool want2 = cloud_target.nearest(q[i], bound, &pt2, &id2);
          QCOMPARE(cloud_cache.nearest(cloud_target, i, q[i], bound, &pt3, &id3), want2);
          if (want2) {
            QCOMPARE(pt3, pt2);
            QCOMPARE(id3, id2);
            ++checked;
          }
        }
      }
      QVERIFY(checked > 10000);
    }
  }
};

QTEST_APPLESS_MAIN(TestNearestCache)
#include "test_nearest_cache.moc"
