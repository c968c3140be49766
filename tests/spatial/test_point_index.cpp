// KdTree3f and NearestTree3f against brute force over the same points: every query of
// core/spatial/point_index.hpp (nearest within a bound, within a radius with the overflow
// report, k nearest, the unlimited count), both inclusive at the bound, and the degenerate
// inputs (empty, all points equal, queries that are not finite).
#include <QtTest/QtTest>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/spatial/kd_tree.hpp"
#include "core/spatial/nearest_tree.hpp"
#include "tests/common/scene_points.hpp"

using namespace wl;

static_assert(KnnPointIndex3f<KdTree3f>);
static_assert(PointIndex3f<NearestTree3f>);

namespace {

// The brute-force answers for one query and radius.
struct Brute {
  long nearest = -1;
  float nearest_d2 = 0;
  std::vector<std::uint32_t> within;  // sorted
  std::vector<std::pair<float, std::uint32_t>> by_distance;
};

Brute bruteForce(const std::vector<Eigen::Vector3f>& pts, const Eigen::Vector3f& q, float r) {
  Brute b;
  float best = r * r;
  for (std::uint32_t i = 0; i < pts.size(); ++i) {
    const float d2 = (pts[i] - q).squaredNorm();
    b.by_distance.push_back({d2, i});
    if (d2 <= r * r) b.within.push_back(i);
    if (d2 <= best) {
      best = d2;
      b.nearest = i;
    }
  }
  b.nearest_d2 = best;
  std::sort(b.by_distance.begin(), b.by_distance.end());
  return b;
}

// nearest() and within() of any point index against the brute-force answer.
template <PointIndex3f Index>
int checkIndex(const Index& index, const Brute& want, const Eigen::Vector3f& q, float r) {
  std::uint32_t idx = 0;
  float d2 = 0;
  const bool ok = index.nearest(q, r, &idx, &d2);
  if (ok != (want.nearest >= 0)) return -1;
  // The same point; its squared distance to within rounding (nanoflann sums the squared
  // differences in its own order, Eigen's squaredNorm in another: they differ in the last bit).
  if (ok && (std::abs(d2 - want.nearest_d2) > 1e-6f * std::max(1.f, want.nearest_d2) ||
             long(idx) != want.nearest))
    return -1;
  std::uint32_t got[64];
  const int n = index.within(q, r, got, 64);
  if (want.within.size() > 64) return n == 65 ? int(ok) : -1;  // overflow reported, not truncated
  if (n != int(want.within.size())) return -1;
  std::sort(got, got + n);
  if (!std::equal(want.within.begin(), want.within.end(), got)) return -1;
  return int(ok);
}

}  // namespace

class TestPointIndex : public QObject {
  Q_OBJECT
 private slots:
  void queriesMatchBruteForce() {
    const auto pts = test::sceneCloud(4000, 1u);
    const KdTree3f kd(pts);
    const NearestTree3f fast(pts);
    QCOMPARE(kd.size(), pts.size());
    QCOMPARE(fast.size(), pts.size());
    int found = 0, overflowed = 0;
    for (const Eigen::Vector3f& q : test::queryPoints(1500, 2u)) {
      for (float r : {0.05f, 0.3f, 2.f}) {
        const Brute want = bruteForce(pts, q, r);
        const int a = checkIndex(kd, want, q, r);
        const int b = checkIndex(fast, want, q, r);
        QVERIFY2(a >= 0, "KdTree3f disagrees with brute force");
        QVERIFY2(b >= 0, "NearestTree3f disagrees with brute force");
        found += a;
        overflowed += want.within.size() > 64;
        QCOMPARE(kd.countWithin(q, r), want.within.size());
      }
      const Brute all = bruteForce(pts, q, 0.f);
      std::uint32_t ki[10];
      float kdist[10];
      QCOMPARE(kd.knn(q, 10, ki, kdist), 10);
      for (int j = 0; j < 10; ++j) {
        QCOMPARE(kdist[j], all.by_distance[j].first);  // QCOMPARE of floats: to within rounding
        QCOMPARE(ki[j], all.by_distance[j].second);
      }
    }
    QVERIFY(found > 1000);      // the found branch was exercised
    QVERIFY(overflowed > 100);  // and the overflow report
  }

  // A point exactly at distance r counts for nearest(), within() and countWithin().
  void boundIsInclusive() {
    const std::vector<Eigen::Vector3f> pts = {{0, 0, 0}, {0.5f, 0, 0}, {3, 0, 0}};
    const KdTree3f kd(pts);
    const NearestTree3f fast(pts);
    const Eigen::Vector3f q(1, 0, 0);
    std::uint32_t idx = 9;
    float d2 = 0;
    QVERIFY(kd.nearest(q, 0.5f, &idx, &d2));
    QCOMPARE(idx, 1u);
    QVERIFY(fast.nearest(q, 0.5f, &idx, &d2));
    QCOMPARE(idx, 1u);
    std::uint32_t got[4];
    QCOMPARE(kd.within(q, 1.f, got, 4), 2);
    QCOMPARE(fast.within(q, 1.f, got, 4), 2);
    QCOMPARE(kd.countWithin(q, 1.f), std::size_t(2));
    QVERIFY(!kd.nearest(q, 0.49f, &idx, &d2));
  }

  void degenerateInputs() {
    // (KdTree3f keeps a reference to its points: they must outlive it.)
    const std::vector<Eigen::Vector3f> none, equal(50, Eigen::Vector3f(1, 1, 1));
    const KdTree3f kd_empty(none), kd_same(equal);
    const NearestTree3f fast_empty(none), fast_same(equal);
    std::uint32_t idx[64];
    float d2[64];
    QVERIFY(!kd_empty.nearest({0, 0, 0}, 1.f, idx, d2));
    QVERIFY(!fast_empty.nearest({0, 0, 0}, 1.f, idx, d2));
    QCOMPARE(kd_empty.knn({0, 0, 0}, 3, idx, d2), 0);
    QCOMPARE(kd_empty.within({0, 0, 0}, 1.f, idx, 64), 0);
    QCOMPARE(fast_empty.within({0, 0, 0}, 1.f, idx, 64), 0);
    QVERIFY(kd_same.nearest({1, 1, 1.5f}, 1.f, idx, d2));
    QCOMPARE(d2[0], 0.25f);
    QVERIFY(fast_same.nearest({1, 1, 1.5f}, 1.f, idx, d2));
    QCOMPARE(d2[0], 0.25f);
    QVERIFY(!kd_same.nearest({1, 1, 2.5f}, 1.f, idx, d2));
    QVERIFY(!fast_same.nearest({1, 1, 2.5f}, 1.f, idx, d2));
    QCOMPARE(kd_same.within({1, 1, 1.2f}, 0.5f, idx, 0), 1);  // overflow of an empty buffer
    QCOMPARE(fast_same.within({1, 1, 1.2f}, 0.5f, idx, 0), 1);
    QCOMPARE(kd_same.within({1, 1, 1.2f}, 0.5f, idx, 64), 50);
    QCOMPARE(kd_same.knn({1, 1, 1}, 60, idx, d2), 50);  // k beyond the size: all of them
    // Queries that are not finite find nothing.
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const Eigen::Vector3f bad(nan, 0, 0);
    QVERIFY(!kd_same.nearest(bad, 1e9f, idx, d2));
    QVERIFY(!fast_same.nearest(bad, 1e9f, idx, d2));
    QCOMPARE(kd_same.knn(bad, 3, idx, d2), 0);
    QCOMPARE(kd_same.within(bad, 1e9f, idx, 64), 0);
    QCOMPARE(fast_same.within(bad, 1e9f, idx, 64), 0);
    QCOMPARE(kd_same.countWithin(bad, 1e9f), std::size_t(0));
  }
};

QTEST_APPLESS_MAIN(TestPointIndex)
#include "test_point_index.moc"
