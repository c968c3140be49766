// CellThinning (the filtered_dense thinning of the mesh stage) against a brute-force
// reference: every cell's centroid, point count and summed view direction, in cell-key
// order whatever the insertion order; non-finite and out-of-range points skipped.
#include <QtTest/QtTest>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <tuple>

#include "core/common/error.hpp"
#include "core/surface/cell_thinning.hpp"

using namespace wl;

class TestCellThinning : public QObject {
  Q_OBJECT
 private slots:
  void centroidsMatchBruteForce() {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-3.f, 3.f);
    std::vector<Eigen::Vector3f> pts(20000), dirs(20000);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      pts[i] = {u(rng), u(rng), 0.3f * u(rng)};
      dirs[i] = Eigen::Vector3f(u(rng), u(rng), u(rng)).normalized();
    }
    const double cell = 0.25;
    // Reference: cells by (floor x, floor y, floor z); the key order of the class is the
    // lexicographic order of the cell indices (offset to unsigned), i.e. of the tuple.
    std::map<std::tuple<long, long, long>, std::tuple<Eigen::Vector3d, Eigen::Vector3d, int>> ref;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const auto k =
          std::make_tuple(long(std::floor(pts[i].x() / cell)), long(std::floor(pts[i].y() / cell)),
                          long(std::floor(pts[i].z() / cell)));
      auto& [sum, dir, n] =
          ref.try_emplace(k, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0).first->second;
      sum += pts[i].cast<double>();
      dir += dirs[i].cast<double>();
      ++n;
    }
    CellThinning forward(cell), backward(cell);
    for (std::size_t i = 0; i < pts.size(); ++i) forward.add(pts[i], dirs[i]);
    for (std::size_t i = pts.size(); i-- > 0;) backward.add(pts[i], dirs[i]);
    const CellThinning::Result a = forward.result(), b = backward.result();
    QCOMPARE(a.points.size(), ref.size());
    QCOMPARE(forward.pointsAdded(), pts.size());
    std::size_t j = 0;
    for (const auto& [k, v] : ref) {
      const auto& [sum, dir, n] = v;
      QCOMPARE(int(a.counts[j]), n);
      // Centroids in double, stored as float: 1e-6 m covers the float rounding at 3 m.
      QVERIFY((a.points[j].cast<double>() - sum / n).norm() < 1e-6);
      QVERIFY((a.view_dirs[j].cast<double>() - dir).norm() < 1e-4 * n);  // float sums
      // The same cells in the same order from the reversed insertion order.
      QCOMPARE(b.counts[j], a.counts[j]);
      QVERIFY((b.points[j] - a.points[j]).norm() < 1e-6f);
      ++j;
    }
  }

  void skipsBadPointsAndRejectsBadCells() {
    CellThinning t(0.1);
    t.add({0.05f, 0.05f, 0.05f});
    t.add({std::numeric_limits<float>::quiet_NaN(), 0.f, 0.f});
    t.add({std::numeric_limits<float>::infinity(), 0.f, 0.f});
    t.add({1e6f, 0.f, 0.f});  // 1e7 cells: beyond the +-2^20 cell range
    QCOMPARE(t.pointsAdded(), std::size_t(1));
    QCOMPARE(t.skipped(), std::size_t(3));
    QCOMPARE(t.result().points.size(), std::size_t(1));
    QVERIFY_THROWS_EXCEPTION(UsageError, CellThinning(0.0));
    QVERIFY_THROWS_EXCEPTION(UsageError, CellThinning(std::numeric_limits<double>::infinity()));
  }
};

QTEST_APPLESS_MAIN(TestCellThinning)
#include "test_cell_thinning.moc"
