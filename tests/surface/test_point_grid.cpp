// The ball-pivoting neighbour grid (core/surface/point_grid.hpp) against brute force:
// the runs of a 27-cell query hold exactly the points of those cells, for several block
// sizes (cells on block faces, blocks of one cell), query points in empty cells and far
// outside the cloud; renumbering keeps the blocks.
#include <QtTest/QtTest>
#include <algorithm>
#include <cmath>
#include <random>

#include "core/common/error.hpp"
#include "core/surface/point_grid.hpp"

using namespace wl;
using surface::PointGrid;

namespace {

// Clustered random points: dense patches (several points per cell) and empty space.
std::vector<Eigen::Vector3f> clusteredPoints(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  std::vector<Eigen::Vector3f> centres;
  for (int i = 0; i < 12; ++i) centres.emplace_back(3 * u(rng), 3 * u(rng), 3 * u(rng));
  std::vector<Eigen::Vector3f> pts;
  for (std::size_t i = 0; i < n; ++i)
    pts.push_back(centres[i % centres.size()] + 0.6f * Eigen::Vector3f(u(rng), u(rng), u(rng)));
  return pts;
}

// The points whose cell (same origin and size as the grid) is within one cell of q's.
std::vector<int> bruteNear(const std::vector<Eigen::Vector3f>& pts, const Eigen::Vector3f& origin,
                           float cell, const Eigen::Vector3f& q) {
  auto cellOf = [&](const Eigen::Vector3f& p) {
    const Eigen::Vector3f c = (p - origin) / cell;
    return Eigen::Vector3i(int(std::floor(c.x())), int(std::floor(c.y())), int(std::floor(c.z())));
  };
  const Eigen::Vector3i cq = cellOf(q);
  std::vector<int> out;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (((cellOf(pts[i]) - cq).array().abs() <= 1).all()) out.push_back(int(i));
  return out;
}

}  // namespace

class TestPointGrid : public QObject {
  Q_OBJECT
 private slots:
  void queriesMatchBruteForce() {
    const std::vector<Eigen::Vector3f> pts = clusteredPoints(6000, 3);
    std::vector<Eigen::Vector3f> normals(pts.size(), Eigen::Vector3f::UnitZ());
    Eigen::Vector3f lo = pts[0];
    for (const auto& p : pts) lo = lo.cwiseMin(p);
    const float cell = 0.21f;
    const Eigen::Vector3f origin =
        lo - Eigen::Vector3f::Constant(cell);  // the grid's one-cell margin
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-5.f, 5.f);
    for (int block_cells : {1, 3, 8, 64}) {
      const PointGrid grid(pts, cell, block_cells, normals);
      QCOMPARE(grid.sortedNormals().size(), pts.size());
      std::size_t in_blocks = 0;
      for (std::size_t b = 0; b < grid.blockCount(); ++b) {
        for (int i : grid.blockPoints(b)) QCOMPARE(grid.blockOf(i), int(b));
        in_blocks += grid.blockPoints(b).size();
      }
      QCOMPARE(in_blocks, pts.size());
      // Queries at the points themselves (occupied cells: cached runs), at random places
      // (mostly empty cells, some outside the cloud's box).
      std::vector<Eigen::Vector3f> queries(pts.begin(), pts.begin() + 400);
      for (int i = 0; i < 400; ++i) queries.emplace_back(u(rng), u(rng), u(rng));
      queries.emplace_back(1e4f, -1e4f, 3.f);
      for (const auto& q : queries) {
        std::vector<int> got;
        grid.forEachRunNear(q, [&](std::uint32_t begin, std::uint32_t end) {
          QVERIFY(begin < end);
          for (std::uint32_t s = begin; s < end; ++s) {
            got.push_back(grid.order()[s]);
            QCOMPARE(grid.sortedPoints()[s], pts[std::size_t(grid.order()[s])]);
          }
        });
        std::sort(got.begin(), got.end());
        QVERIFY(std::adjacent_find(got.begin(), got.end()) == got.end());  // no point twice
        const std::vector<int> want = bruteNear(pts, origin, cell, q);
        if (got != want)
          QFAIL(qPrintable(QString("block %1: query (%2 %3 %4): %5 points, brute force %6")
                               .arg(block_cells)
                               .arg(q.x())
                               .arg(q.y())
                               .arg(q.z())
                               .arg(got.size())
                               .arg(want.size())));
      }
    }
  }

  void renumberKeepsBlocks() {
    const std::vector<Eigen::Vector3f> pts = clusteredPoints(3000, 5);
    PointGrid grid(pts, 0.3f, 4);
    std::vector<int> block_before(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) block_before[i] = grid.blockOf(int(i));
    const std::vector<Eigen::Vector3f> renumbered = grid.sortedPoints();
    const std::vector<int> former = grid.renumber(renumbered);
    QCOMPARE(former.size(), pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      QCOMPARE(grid.order()[i], int(i));
      QCOMPARE(renumbered[i], pts[std::size_t(former[i])]);
      QCOMPARE(grid.blockOf(int(i)), block_before[std::size_t(former[i])]);
    }
    const std::vector<Eigen::Vector3f> wrong(10);
    QVERIFY_THROWS_EXCEPTION(UsageError, grid.renumber(wrong));
  }

  void rejectsBadInput() {
    std::vector<Eigen::Vector3f> pts{{0, 0, 0}, {1, 1, 1}};
    QVERIFY_THROWS_EXCEPTION(UsageError, PointGrid(pts, 0.f, 4));
    QVERIFY_THROWS_EXCEPTION(UsageError, PointGrid(pts, 0.1f, 4, std::vector<Eigen::Vector3f>(1)));
    QVERIFY_THROWS_EXCEPTION(UsageError, PointGrid(pts, 1e-7f, 4));  // > 2 million cells per axis
    pts.emplace_back(std::nanf(""), 0.f, 0.f);
    QVERIFY_THROWS_EXCEPTION(UsageError, PointGrid(pts, 0.1f, 4));
  }
};

QTEST_APPLESS_MAIN(TestPointGrid)
#include "test_point_grid.moc"
