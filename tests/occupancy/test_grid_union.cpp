// Grid union (Algorithm 3 line 13) against a voxel-by-voxel reference: every voxel known
// to either grid gets max / clamped sum of the two log-odds, or the one known value; and
// the source of every voxel of the union (voxel_sources.hpp) against the same reference.
#include <octomap/OcTree.h>

#include <QtTest/QtTest>
#include <map>
#include <tuple>

#include "core/common/error.hpp"
#include "core/occupancy/grid_union.hpp"
#include "core/occupancy/occupancy_export.hpp"
#include "core/occupancy/occupancy_fusion.hpp"
#include "core/occupancy/voxel_sources.hpp"
#include "tests/common/synthetic_scene.hpp"

using namespace wl;

namespace {

using VoxelMap = std::map<std::tuple<int, int, int>, float>;

// All voxels of a tree with their log-odds (pruned leaves expanded).
VoxelMap voxels(const octomap::OcTree& t) {
  VoxelMap out;
  for (auto it = t.begin_leafs(), end = t.end_leafs(); it != end; ++it) {
    const unsigned n = 1u << (t.getTreeDepth() - it.getDepth());
    const double half = 0.5 * it.getSize() - 0.5 * t.getResolution();
    const octomap::point3d c = it.getCoordinate();
    const octomap::OcTreeKey k0 = t.coordToKey(c.x() - half, c.y() - half, c.z() - half);
    for (unsigned z = 0; z < n; ++z)
      for (unsigned y = 0; y < n; ++y)
        for (unsigned x = 0; x < n; ++x) out[{k0[0] + x, k0[1] + y, k0[2] + z}] = it->getLogOdds();
  }
  return out;
}

// Two small grids that overlap in part: "LiDAR" from above, "sonar" from below.
std::pair<std::unique_ptr<octomap::OcTree>, std::unique_ptr<octomap::OcTree>> twoGrids() {
  OccupancyParams p;
  p.voxel_size_m = 0.25;
  p.max_range_m = 8;
  p.prob_miss = 0.4;  // OctoMap's own, the figures below were measured with it
  test::SyntheticScanOptions a;
  a.scans = 3;
  a.channels = 8;
  a.azimuth_steps = 200;
  a.path_end_x_m = 6;
  test::SyntheticScanOptions b = a;
  b.seed = 9;
  b.path_start_x_m = 3;
  b.path_end_x_m = 10;
  auto sa = test::makeSyntheticScans(a);
  auto sb = test::makeSyntheticScans(b);
  for (auto& s : sb.scans) s.origin_m.z() -= 2.0;  // a sensor below the waterline
  return {fuseOccupancy(sa.dense, sa.scans, p).tree, fuseOccupancy(sb.dense, sb.scans, p).tree};
}

void checkPrunedAndCounted(const octomap::OcTree& t) {
  QCOMPARE(t.size(), t.calcNumNodes());
  for (auto it = t.begin_tree(), end = t.end_tree(); it != end; ++it)
    if (t.nodeHasChildren(&*it)) QVERIFY(!t.isNodeCollapsible(&*it));
}

}  // namespace

class TestGridUnion : public QObject {
  Q_OBJECT

 private slots:
  void unionMatchesVoxelwiseReference_data() {
    QTest::addColumn<int>("rule");
    QTest::newRow("sum") << int(UnionRule::SumLogOdds);
    QTest::newRow("max") << int(UnionRule::MaxLogOdds);
  }
  void unionMatchesVoxelwiseReference() {
    QFETCH(int, rule);
    auto [a, b] = twoGrids();
    const VoxelMap va = voxels(*a), vb = voxels(*b);
    const auto u = occupancyUnion(*a, *b, UnionRule(rule));
    const VoxelMap vu = voxels(*u);
    const float lo = a->getClampingThresMinLog(), hi = a->getClampingThresMaxLog();
    std::size_t both = 0;
    VoxelMap expected = va;
    for (const auto& [k, l] : vb) {
      auto it = expected.find(k);
      if (it == expected.end()) {
        expected[k] = l;
        continue;
      }
      ++both;
      const float v =
          UnionRule(rule) == UnionRule::SumLogOdds ? it->second + l : std::max(it->second, l);
      it->second = std::clamp(v, lo, hi);
    }
    qInfo("voxels: a %zu, b %zu, both %zu, union %zu", va.size(), vb.size(), both, vu.size());
    QVERIFY(both > 1000);  // the grids really overlap
    QCOMPARE(vu.size(), expected.size());
    for (const auto& [k, l] : expected) {
      auto it = vu.find(k);
      QVERIFY(it != vu.end());
      // Same float operations on both sides: exact.
      QCOMPARE(it->second, l);
    }
    checkPrunedAndCounted(*u);
    // The inputs are unchanged.
    QVERIFY(voxels(*a) == va);
  }

  // Every exported voxel's source from the two grids' own log-odds before the union: sonar
  // where only the sonar grid is net occupied, both where both are, LiDAR otherwise; the
  // labels survive the round trip through occupancy.ply and voxel_sources.bin.
  void sourcesMatchVoxelwiseReference() {
    auto [a, b] = twoGrids();
    const VoxelMap va = voxels(*a), vb = voxels(*b);
    const VoxelSources sources = unionVoxelSources(*a, *b);
    mergeOccupancyInto(*a, *b, UnionRule::SumLogOdds);
    OccupiedVoxels occ = occupiedCentres(*a, 0.5);
    labelVoxelSources(occ, *a, sources);
    std::size_t count[3] = {0, 0, 0};
    for (std::size_t i = 0; i < occ.centres.size(); ++i) {
      const Eigen::Vector3f& c = occ.centres.points[i];
      const octomap::OcTreeKey k = a->coordToKey(c.x(), c.y(), c.z());
      const auto ia = va.find({k[0], k[1], k[2]}), ib = vb.find({k[0], k[1], k[2]});
      const bool lidar = ia != va.end() && ia->second > 0, sonar = ib != vb.end() && ib->second > 0;
      const int expected = sonar ? (lidar ? 2 : 1) : 0;
      QCOMPARE(int(occ.centres.source[i]), expected);
      ++count[expected];
    }
    // The scene gives all three kinds (else the comparison above proves little).
    QVERIFY2(count[0] > 50 && count[1] > 50 && count[2] > 10,
             qPrintable(QString("%1 %2 %3").arg(count[0]).arg(count[1]).arg(count[2])));
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "wl_union_sources";
    std::filesystem::create_directories(dir);
    writeVoxelSources(dir / "voxel_sources.bin", sources);
    QCOMPARE(readVoxelSources(dir / "voxel_sources.bin"), sources);
    writeOccupancyPly(dir / "occupancy.ply", occ);
    QCOMPARE(readOccupancyPly(dir / "occupancy.ply").centres.source, occ.centres.source);
  }

  void unionWithEmptyIsIdentity() {
    auto [a, b] = twoGrids();
    octomap::OcTree empty(a->getResolution());
    auto u = occupancyUnion(empty, *a);
    QVERIFY(voxels(*u) == voxels(*a));
    checkPrunedAndCounted(*u);
    auto u2 = occupancyUnion(*a, empty);
    QVERIFY(*u2 == *a);
  }

  void differentResolutionsAreRefused() {
    octomap::OcTree a(0.1), b(0.2);
    QVERIFY_THROWS_EXCEPTION(UsageError, mergeOccupancyInto(a, b));
  }
};

QTEST_APPLESS_MAIN(TestGridUnion)
#include "test_grid_union.moc"
