// KdTree3f (nearest, knn, within), NearestTree3f (nearest, within) and VoxelMap::within against brute force over the same
// points, and NearestCache (the ICP's reuse of earlier matches) against the targets' own
// nearest() on queries that move as ICP iterations move them: the cache must return the
// very same point, not merely a close one.
#include <QtTest/QtTest>
#include <algorithm>
#include <cmath>
#include <random>

#include "core/registration/icp.hpp"
#include "core/registration/kd_tree.hpp"
#include "core/registration/nearest_cache.hpp"
#include "core/registration/nearest_tree.hpp"
#include "core/registration/voxel_map.hpp"

using namespace wl;

namespace {

// Points on three planes plus clutter, like a LiDAR view of a deck, a wall and a pillar.
std::vector<Eigen::Vector3f> sceneCloud(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-5.f, 5.f);
  std::vector<Eigen::Vector3f> p;
  for (std::size_t i = 0; i < n; ++i) {
    switch (i % 4) {
      case 0: p.push_back({u(rng), u(rng), 0.f}); break;
      case 1: p.push_back({u(rng), 2.f, u(rng)}); break;
      case 2: p.push_back({-3.f, u(rng), u(rng)}); break;
      default: p.push_back({u(rng), u(rng), u(rng)}); break;
    }
  }
  return p;
}

std::vector<Eigen::Vector3f> queries(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-6.f, 6.f);
  std::vector<Eigen::Vector3f> q;
  for (std::size_t i = 0; i < n; ++i) q.push_back({u(rng), u(rng), u(rng)});
  return q;
}

}  // namespace

class TestKdTree : public QObject {
  Q_OBJECT
 private slots:
  void nearestKnnWithinAreExact() {
    const auto pts = sceneCloud(4000, 1u);
    const KdTree3f tree(pts);
    const NearestTree3f fast(pts);
    QCOMPARE(tree.size(), pts.size());
    QCOMPARE(fast.size(), pts.size());
    int found = 0;
    for (const Eigen::Vector3f& q : queries(1500, 2u)) {
      for (float r : {0.05f, 0.3f, 2.f}) {
        // Brute force: nearest within r, the 10 nearest, and everything within r.
        float best = r * r;
        long best_i = -1;
        std::vector<std::pair<float, std::uint32_t>> all;
        for (std::uint32_t i = 0; i < pts.size(); ++i) {
          const float d2 = (pts[i] - q).squaredNorm();
          all.push_back({d2, i});
          if (d2 <= best) {
            best = d2;
            best_i = i;
          }
        }
        std::uint32_t idx = 0;
        float d2 = 0;
        const bool ok = tree.nearest(q, r, &idx, &d2);
        QCOMPARE(ok, best_i >= 0);
        if (ok) {
          QCOMPARE(d2, best);  // equal distance (random floats: the same point)
          QCOMPARE(static_cast<long>(idx), best_i);
          ++found;
        }
        std::uint32_t fidx = 0;
        float fd2 = 0;
        QCOMPARE(fast.nearest(q, r, &fidx, &fd2), best_i >= 0);
        if (best_i >= 0) {
          QCOMPARE(fd2, best);
          QCOMPARE(static_cast<long>(fidx), best_i);
        }
        std::vector<std::uint32_t> in_incl;
        for (const auto& [d, i] : all)
          if (d <= r * r) in_incl.push_back(i);  // NearestTree3f::within is inclusive
        std::uint32_t fgot[64];
        const int fn = fast.within(q, r, fgot, 64);
        if (in_incl.size() > 64) {
          QCOMPARE(fn, 65);
        } else {
          QCOMPARE(fn, static_cast<int>(in_incl.size()));
          std::sort(fgot, fgot + fn);
          QVERIFY(std::equal(in_incl.begin(), in_incl.end(), fgot));
        }
        std::vector<std::uint32_t> in;
        for (const auto& [d, i] : all)
          if (d < r * r) in.push_back(i);  // KdTree3f::within is strict
        std::uint32_t got[64];
        const int n = tree.within(q, r, got, 64);
        if (in.size() > 64) {
          QCOMPARE(n, 65);  // overflow is reported, not truncated silently
        } else {
          QCOMPARE(n, static_cast<int>(in.size()));
          std::sort(got, got + n);
          QVERIFY(std::equal(in.begin(), in.end(), got));
        }
      }
      std::vector<std::pair<float, std::uint32_t>> sorted;
      for (std::uint32_t i = 0; i < pts.size(); ++i) sorted.push_back({(pts[i] - q).squaredNorm(), i});
      std::sort(sorted.begin(), sorted.end());
      std::uint32_t ki[10];
      float kd[10];
      QCOMPARE(tree.knn(q, 10, ki, kd), 10);
      for (int j = 0; j < 10; ++j) {
        QCOMPARE(kd[j], sorted[j].first);
        QCOMPARE(ki[j], sorted[j].second);
      }
    }
    QVERIFY(found > 1000);  // the found branch was exercised
    // Degenerate inputs: empty, one point, all points equal.
    // (The tree keeps a reference to its points: they must outlive it.)
    const std::vector<Eigen::Vector3f> none, equal(50, Eigen::Vector3f(1, 1, 1));
    const KdTree3f empty(none);
    std::uint32_t idx;
    float d2;
    QVERIFY(!empty.nearest({0, 0, 0}, 1.f, &idx, &d2));
    const KdTree3f same(equal);
    QVERIFY(same.nearest({1, 1, 1.5f}, 1.f, &idx, &d2));
    QCOMPARE(d2, 0.25f);
    QVERIFY(!same.nearest({1, 1, 2.5f}, 1.f, &idx, &d2));
    const NearestTree3f fast_empty(none), fast_same(equal);
    QVERIFY(!fast_empty.nearest({0, 0, 0}, 1.f, &idx, &d2));
    QVERIFY(fast_same.nearest({1, 1, 1.5f}, 1.f, &idx, &d2));
    QCOMPARE(d2, 0.25f);
    QVERIFY(!fast_same.nearest({1, 1, 2.5f}, 1.f, &idx, &d2));
    QCOMPARE(fast_same.within({1, 1, 1.2f}, 0.5f, &idx, 0), 1);  // overflow of an empty buffer
  }

  void voxelMapWithinIsExact() {
    VoxelMap map(0.5, 6);
    PointCloud c;
    c.points = sceneCloud(6000, 3u);
    map.insert(c, Pose::Identity());
    const PointCloud stored = map.pointCloud();
    for (const Eigen::Vector3f& q : queries(800, 4u)) {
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
    c.points = sceneCloud(8000, 5u);
    VoxelMap map(1.0, 20);
    map.insert(c, Pose::Identity());
    const IcpCloudTarget cloud_target(c, 10, false);
    const auto start = queries(3000, 6u);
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
            bool nearest(const Eigen::Vector3f& x, float r, Eigen::Vector3f* p, std::uint32_t* v) const {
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

QTEST_APPLESS_MAIN(TestKdTree)
#include "test_kd_tree.moc"
