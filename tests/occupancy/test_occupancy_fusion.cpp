// Our parallel fusion against OctoMap 1.9.7's own OcTree::insertPointCloud(cloud, origin,
// max_range, lazy_eval=false, discretize=false) on the same scans: every leaf (key,
// depth) must exist in both trees and carry the same log-odds, and the node counts must
// agree. Both sides add the same float increments in the same per-voxel order, so the
// values are expected to be bit-identical; the 1e-6 tolerance only absorbs printing.
#include <octomap/OcTree.h>

#include <QtTest/QtTest>
#include <atomic>

#include "core/common/error.hpp"
#include "core/io/pcd.hpp"
#include "core/occupancy/occupancy_fusion.hpp"
#include "tests/common/synthetic_scene.hpp"
#include "tests/common/test_support.hpp"
#include "tests/occupancy/tree_compare.hpp"

using namespace wl;

namespace {

constexpr double kLogOddsTolerance = 1e-6;

void requireIdentical(const octomap::OcTree& ours, const octomap::OcTree& ref, const char* what) {
  const test::TreeDiff d = test::diffTrees(ours, ref);
  qInfo("%s: %llu leaves (ours) / %llu (OctoMap), %llu nodes / %llu, max |dlogodds| %.3g", what,
        (unsigned long long)d.leaves_a, (unsigned long long)d.leaves_b,
        (unsigned long long)ours.size(), (unsigned long long)ref.size(), d.max_log_odds_diff);
  QVERIFY2(d.missing_in_b == 0 && d.missing_in_a == 0, d.first_problem.c_str());
  QCOMPARE(d.leaves_a, d.leaves_b);
  QVERIFY(d.leaves_a > 0);
  QVERIFY(d.max_log_odds_diff <= kLogOddsTolerance);
  QCOMPARE(ours.size(), ref.size());
  QCOMPARE(ours.size(), ours.calcNumNodes());  // our node counter is right
  QVERIFY(ours == ref);                        // OctoMap's own structural + value equality
}

// A real cloud cut into three "scans" seen from three made-up origins around it.
test::SyntheticScanSet realCloudAsScans(const PointCloud& cloud) {
  test::SyntheticScanSet s;
  s.dense = cloud;
  const Bounds3f b = cloud.bounds();
  const Eigen::Vector3d lo = b.min.cast<double>(), hi = b.max.cast<double>();
  const Eigen::Vector3d c = 0.5 * (lo + hi), ext = hi - lo;
  const double r = ext.maxCoeff();
  const Eigen::Vector3d origins[3] = {c + Eigen::Vector3d(1.5 * r, -1.0 * r, 0.5 * r),
                                      c + Eigen::Vector3d(-2.0 * r, 0.3 * r, 0.2 * r),
                                      c + Eigen::Vector3d(0.1 * r, 2.5 * r, -0.4 * r)};
  const std::size_t n = cloud.size();
  for (int i = 0; i < 3; ++i)
    s.scans.push_back({n * i / 3, n * (i + 1) / 3 - n * i / 3, origins[i]});
  return s;
}

// OctoMap 1.9's own sensor model (prob_miss 0.4) and no range limit: what
// OccupancyParams{} was before it took the pipeline's defaults (prob_miss 0.47, 60 m); the
// figures below were measured with these.
OccupancyParams octomapDefaults() {
  OccupancyParams p;
  p.prob_miss = 0.4;
  p.max_range_m = 0;
  return p;
}

}  // namespace

class TestOccupancyFusion : public QObject {
  Q_OBJECT

 private slots:
  void syntheticScansMatchOctomap() {
    test::SyntheticScanOptions opt;
    opt.scans = 5;
    opt.channels = 16;
    opt.azimuth_steps = 720;
    const auto set = test::makeSyntheticScans(opt);
    qInfo("%zu points", set.dense.size());
    QVERIFY(set.dense.size() > 30000);
    OccupancyParams p = octomapDefaults();  // the paper's 8 cm, unlimited range
    const auto ours = fuseOccupancy(set.dense, set.scans, p);
    const auto ref = fuseOccupancyWithOctomap(set.dense, set.scans, p);
    requireIdentical(*ours.tree, *ref, "synthetic, 5 scans, 8 cm");
    QCOMPARE(ours.stats.rays, std::uint64_t(set.dense.size()));
  }

  void maxRangeClipsLikeOctomap() {
    test::SyntheticScanOptions opt;
    opt.scans = 4;
    opt.channels = 16;
    opt.azimuth_steps = 600;
    opt.seed = 7;
    const auto set = test::makeSyntheticScans(opt);
    OccupancyParams p = octomapDefaults();
    p.voxel_size_m = 0.1;
    p.max_range_m = 12.0;  // the quay wall at 45 m and far ground are cut
    const auto ours = fuseOccupancy(set.dense, set.scans, p);
    QVERIFY(ours.stats.clipped_rays > 1000);  // the clipping branch really runs
    const auto ref = fuseOccupancyWithOctomap(set.dense, set.scans, p);
    requireIdentical(*ours.tree, *ref, "synthetic, max range 12 m");
  }

  void clampingAndPruningMatchOctomap() {
    // Ten passes from the same few origins drive voxels into the clamping bounds
    // (early abort in updateNode) and let free space prune into coarse leaves.
    test::SyntheticScanOptions opt;
    opt.scans = 3;
    opt.channels = 8;
    opt.azimuth_steps = 360;
    opt.path_end_x_m = 2.0;
    auto base = test::makeSyntheticScans(opt);
    test::SyntheticScanSet set;
    for (int pass = 0; pass < 10; ++pass)
      for (const ScanSpan& s : base.scans) {
        set.scans.push_back({set.dense.size(), s.count, s.origin_m});
        for (std::size_t i = s.begin; i < s.begin + s.count; ++i)
          set.dense.points.push_back(base.dense.points[i]);
      }
    OccupancyParams p = octomapDefaults();
    p.voxel_size_m = 0.2;
    p.prob_hit = 0.8;
    p.prob_miss = 0.3;
    const auto ours = fuseOccupancy(set.dense, set.scans, p);
    const auto ref = fuseOccupancyWithOctomap(set.dense, set.scans, p);
    requireIdentical(*ours.tree, *ref, "repeated scans, clamping");
    std::size_t clamped = 0, pruned = 0;
    for (auto it = ours.tree->begin_leafs(); it != ours.tree->end_leafs(); ++it) {
      if (it->getLogOdds() == ours.tree->getClampingThresMinLog() ||
          it->getLogOdds() == ours.tree->getClampingThresMaxLog())
        ++clamped;
      if (it.getDepth() < ours.tree->getTreeDepth()) ++pruned;
    }
    qInfo("clamped leaves %zu, pruned leaves %zu", clamped, pruned);
    QVERIFY(clamped > 100);
    QVERIFY(pruned > 10);
  }

  void incrementalInsertMatchesAfterEveryScan() {
    test::SyntheticScanOptions opt;
    opt.scans = 3;
    opt.channels = 8;
    opt.azimuth_steps = 400;
    opt.seed = 3;
    const auto set = test::makeSyntheticScans(opt);
    OccupancyParams p = octomapDefaults();
    p.max_range_m = 25.0;
    OccupancyFusion fusion(p);
    auto ref = makeOcTree(p);
    for (const ScanSpan& s : set.scans) {
      PointCloud scan;
      scan.points.assign(set.dense.points.begin() + long(s.begin),
                         set.dense.points.begin() + long(s.begin + s.count));
      fusion.insertScan(scan, s.origin_m);
      octomap::Pointcloud cloud;
      for (const auto& q : scan.points) cloud.push_back(q.x(), q.y(), q.z());
      const Eigen::Vector3f o = s.origin_m.cast<float>();
      ref->insertPointCloud(cloud, octomap::point3d(o.x(), o.y(), o.z()), p.max_range_m, false,
                            false);
      requireIdentical(fusion.tree(), *ref, "incremental");
    }
    QCOMPARE(fusion.stats().scans, std::uint64_t(3));
  }

  void edgeCasesMatchOctomap() {
    // Points in the origin's own voxel (empty ray), duplicates, points beyond the 16-bit
    // key range (skipped by both), an origin on a voxel border.
    PointCloud c;
    c.points = {{0.01f, 0.01f, 0.01f}, {0.01f, 0.01f, 0.01f}, {3.f, 0.f, 0.f},
                {3.f, 0.f, 0.f},       {0.f, 3.f, 0.f},       {0.f, 0.f, -3.f},
                {1e6f, 0.f, 0.f},      {-2.5f, -2.5f, 2.5f},  {0.16f, 0.08f, 0.0f}};
    std::vector<ScanSpan> scans = {{0, c.size(), {0.0, 0.0, 0.0}},
                                   {0, c.size(), {0.08, 0.16, -0.24}}};
    OccupancyParams p = octomapDefaults();
    const auto ours = fuseOccupancy(c, scans, p);
    const auto ref = fuseOccupancyWithOctomap(c, scans, p);
    requireIdentical(*ours.tree, *ref, "edge cases");
    QCOMPARE(ours.stats.out_of_map, std::uint64_t(2));
  }

  void realCloudsMatchOctomap_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("car6") << "pcl_testdata/car6.pcd";
    QTest::newRow("lamppost") << "pcl_testdata/lamppost.pcd";
    QTest::newRow("milk") << "pcl_testdata/milk.pcd";
    QTest::newRow("bunny") << "pcl_testdata/bunny.pcd";
  }
  void realCloudsMatchOctomap() {
    QFETCH(QString, file);
    WL_REQUIRE_DATA(file.toStdString());
    const PointCloud cloud = readPcd(test::dataDir() / file.toStdString());
    QVERIFY(cloud.size() > 300);
    const auto set = realCloudAsScans(cloud);
    OccupancyParams p = octomapDefaults();
    // About 150 voxels across the object, so that rays cross many voxels whatever the
    // cloud's units (car6 is metres, the bunny a few centimetres).
    const Bounds3f b = cloud.bounds();
    p.voxel_size_m = double((b.max - b.min).maxCoeff()) / 150.0;
    const auto ours = fuseOccupancy(set.dense, set.scans, p);
    const auto ref = fuseOccupancyWithOctomap(set.dense, set.scans, p);
    requireIdentical(*ours.tree, *ref, qPrintable(file));
  }

  void cancellationLeavesTreeUntouched() {
    test::SyntheticScanOptions opt;
    opt.scans = 2;
    opt.channels = 16;
    opt.azimuth_steps = 4000;  // > one progress chunk per scan
    const auto set = test::makeSyntheticScans(opt);
    OccupancyFusion fusion(octomapDefaults());
    std::span<const Eigen::Vector3f> all(set.dense.points);
    fusion.insertScan(all.subspan(set.scans[0].begin, set.scans[0].count), set.scans[0].origin_m);
    const std::size_t before = fusion.tree().size();
    int calls = 0;
    Progress progress;
    progress.setCallback([&](const std::string&, double, const std::string&) {
      if (++calls == 2) progress.cancel();
    });
    QVERIFY_THROWS_EXCEPTION(CancelledError,
                             fusion.insertScan(all.subspan(set.scans[1].begin, set.scans[1].count),
                                               set.scans[1].origin_m, progress));
    QCOMPARE(fusion.tree().size(), before);
    QCOMPARE(fusion.stats().scans, std::uint64_t(1));
  }

  void badParametersAreUsageErrors() {
    OccupancyParams p = octomapDefaults();
    p.voxel_size_m = 0;
    QVERIFY_THROWS_EXCEPTION(UsageError, OccupancyFusion{p});
    p = octomapDefaults();
    p.prob_hit = 0.3;
    QVERIFY_THROWS_EXCEPTION(UsageError, OccupancyFusion{p});
    p = octomapDefaults();
    p.clamp_max = 0.4;
    QVERIFY_THROWS_EXCEPTION(UsageError, OccupancyFusion{p});
    p = octomapDefaults();
    p.max_range_m = std::numeric_limits<double>::quiet_NaN();
    QVERIFY_THROWS_EXCEPTION(UsageError, OccupancyFusion{p});
    PointCloud c;
    c.points = {{1, 2, 3}};
    QVERIFY_THROWS_EXCEPTION(UsageError, fuseOccupancy(c, {{0, 2, {0, 0, 0}}}, octomapDefaults()));
    QVERIFY_THROWS_EXCEPTION(
        UsageError, fuseOccupancy(c, {{0, 1, {std::numeric_limits<double>::infinity(), 0, 0}}},
                                  octomapDefaults()));
  }
};

QTEST_APPLESS_MAIN(TestOccupancyFusion)
#include "test_occupancy_fusion.moc"
