// The occupancy fusion's grazing rule (docs/occupancy.md "Grazing rays") on a surface
// whose truth is known: the underside of a deck (the plane z = 1.65 m), seen only at
// grazing angles from sensors 1 m below it and 6-14 m to its side, as the kayak sees a
// jetty at high tide. Checked against OctoMap's own update of the same scans:
//  - with the rule off, the fusion is OctoMap's insertPointCloud exactly;
//  - with it on, the underside's hit voxels stay occupied where OctoMap erases most;
//  - voxels without a hit (air) end the same in both trees, so free space is OctoMap's;
//  - a ray that crosses the plane steeply still frees a guarded voxel (a real gap).
#include <octomap/OcTree.h>

#include <QtTest/QtTest>
#include <cmath>
#include <random>
#include <set>

#include "core/occupancy/grazing_guard.hpp"
#include "core/occupancy/occupancy_fusion.hpp"
#include "core/occupancy/surface_planes.hpp"
#include "tests/common/test_support.hpp"
#include "tests/occupancy/tree_compare.hpp"

using namespace wl;

namespace {

constexpr float kUnderside = 1.65f;
constexpr float kHalfWidth = 4.0f;  // the deck spans |y| <= 4 m, 0 <= x <= 30 m

struct Scan {
  std::vector<Eigen::Vector3f> points;
  Eigen::Vector3d origin;
};

// Rays from a sensor moving along x at (x, -y_off, 0.65) up to the underside at
// elevations of 2-6 degrees, the hit perturbed by 1 cm of range noise: 300 scans of 300
// rays, so most hit voxels see few rays and many scans pass through them.
std::vector<Scan> grazingScans() {
  constexpr int kScans = 300, kRays = 300;
  constexpr float e0 = 2.f, e1 = 6.f;  // elevations, degrees
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.f, 0.01f);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::vector<Scan> scans;
  for (int k = 0; k < kScans; ++k) {
    Scan s;
    const float y_off = 6.f + 6.f * float(k % 4) / 3.f;
    s.origin = Eigen::Vector3d(1.0 + 29.0 * k / kScans, -y_off, 0.65);
    const Eigen::Vector3f o = s.origin.cast<float>();
    for (int i = 0; i < kRays; ++i) {
      const float az = (u(rng) - 0.5f) * 1.6f;  // radians around +y
      const float el = (e0 + (e1 - e0) * u(rng)) * float(M_PI) / 180.f;
      const Eigen::Vector3f d(std::sin(az) * std::cos(el), std::cos(az) * std::cos(el),
                              std::sin(el));
      const float t = (kUnderside - o.z()) / d.z();
      Eigen::Vector3f p = o + t * d;
      if (p.y() < -kHalfWidth || p.y() > kHalfWidth || p.x() < 0 || p.x() > 30) continue;
      p += d * noise(rng);
      s.points.push_back(p);
    }
    scans.push_back(std::move(s));
  }
  return scans;
}

OccupancyParams params(double clearance_voxels) {
  OccupancyParams p;
  p.grazing_clearance_voxels = clearance_voxels;
  return p;
}

std::set<octomap::OcTreeKey, bool (*)(const octomap::OcTreeKey&, const octomap::OcTreeKey&)>
hitKeys(const octomap::OcTree& tree, const std::vector<Scan>& scans) {
  auto less = [](const octomap::OcTreeKey& a, const octomap::OcTreeKey& b) {
    return std::tie(a[0], a[1], a[2]) < std::tie(b[0], b[1], b[2]);
  };
  std::set<octomap::OcTreeKey, bool (*)(const octomap::OcTreeKey&, const octomap::OcTreeKey&)> keys(
      less);
  for (const Scan& s : scans)
    for (const Eigen::Vector3f& p : s.points) keys.insert(tree.coordToKey(p.x(), p.y(), p.z()));
  return keys;
}

struct Fused {
  std::unique_ptr<octomap::OcTree> tree;
  OccupancyFusionStats stats;
  std::size_t guarded = 0;
};

Fused fuse(const std::vector<Scan>& scans, const OccupancyParams& p, bool with_guard) {
  OccupancyFusion fusion(p);
  occupancy_detail::GrazingGuard guard(
      fusion.tree(), {.fine_cell_m = 3 * p.voxel_size_m, .coarse_cell_m = 12 * p.voxel_size_m});
  if (with_guard) {
    for (const Scan& s : scans) guard.add(s.points);
    guard.finish();
    fusion.useGrazingGuard(&guard);
  }
  for (const Scan& s : scans) fusion.insertScan(s.points, s.origin);
  Fused f;
  f.stats = fusion.stats();
  f.guarded = guard.guardedVoxels();
  f.tree = fusion.releaseTree();
  return f;
}

double occupiedShare(const octomap::OcTree& tree, const std::vector<Scan>& scans) {
  std::size_t n = 0, occ = 0;
  for (const octomap::OcTreeKey& k : hitKeys(tree, scans)) {
    ++n;
    const octomap::OcTreeNode* node = tree.search(k);
    if (node != nullptr && tree.isNodeOccupied(node)) ++occ;
  }
  return n ? double(occ) / double(n) : 0.0;
}

}  // namespace

class TestGrazingRule : public QObject {
  Q_OBJECT
 private slots:
  void planesOfAPlane() {
    // A plane's cells get its normal, a random cloud's none.
    SurfacePlaneField field({});
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1.f, 1.f);
    std::vector<Eigen::Vector3f> pts;
    for (int i = 0; i < 20000; ++i) pts.emplace_back(3.f * u(rng), 3.f * u(rng), 1.65f);
    for (int i = 0; i < 20000; ++i) pts.emplace_back(10.f + u(rng), u(rng), 5.f + u(rng));
    field.add(pts);
    field.finish();
    const SurfacePlane* plane = field.planeAt({0.5f, 0.5f, 1.65f});
    QVERIFY(plane != nullptr);
    QVERIFY(std::abs(std::abs(plane->normal.z()) - 1.f) < 1e-4f);
    QVERIFY(std::abs(plane->centroid.z() - 1.65f) < 1e-4f);
    QVERIFY(field.planeAt({10.2f, 0.1f, 5.1f}) == nullptr);  // clutter: no plane
    QVERIFY(field.planeAt({-20.f, 0.f, 0.f}) == nullptr);    // nothing there
  }

  void offIsOctomap() {
    // The guard built but the rule off (clearance 0): OctoMap's insertPointCloud exactly.
    const std::vector<Scan> scans = grazingScans();
    const Fused ours = fuse(scans, params(0.0), /*with_guard=*/true);
    const OccupancyParams p = params(0.0);
    const std::unique_ptr<octomap::OcTree> tree = makeOcTree(p);  // the same sensor model
    octomap::OcTree& ref = *tree;
    for (const Scan& s : scans) {
      octomap::Pointcloud cloud;
      for (const Eigen::Vector3f& q : s.points) cloud.push_back(q.x(), q.y(), q.z());
      const Eigen::Vector3f o = s.origin.cast<float>();
      ref.insertPointCloud(cloud, octomap::point3d(o.x(), o.y(), o.z()), p.octomapMaxRange(), false,
                           false);
    }
    QVERIFY(*ours.tree == ref);
    QCOMPARE(ours.stats.spared_voxels, std::uint64_t{0});
  }

  void keepsTheUnderside() {
    const std::vector<Scan> scans = grazingScans();
    const Fused octomap_like = fuse(scans, params(1.0), /*with_guard=*/false);
    const Fused guarded = fuse(scans, params(1.0), /*with_guard=*/true);
    const double before = occupiedShare(*octomap_like.tree, scans);
    const double after = occupiedShare(*guarded.tree, scans);
    qInfo(
        "underside hit voxels occupied: %.1f %% (OctoMap's update) -> %.1f %% (grazing rule), "
        "%zu guarded voxels, %llu free updates withheld",
        100 * before, 100 * after, guarded.guarded,
        (unsigned long long)guarded.stats.spared_voxels);
    // OctoMap's update erases much of a surface seen only at 2-6 degrees (61 % kept here,
    // 47 % on the jetty at high tide, docs/occupancy.md); the rule keeps nearly all of it.
    QVERIFY(before < 0.7);
    QVERIFY(after > 0.95);
    QVERIFY(guarded.guarded > 1000);
    QVERIFY(guarded.stats.spared_voxels > 0);
  }

  void airIsUnchanged() {
    // Voxels without a hit: the same state in both trees (free, or unknown).
    const std::vector<Scan> scans = grazingScans();
    const Fused a = fuse(scans, params(1.0), false);
    const Fused b = fuse(scans, params(1.0), true);
    const auto hits = hitKeys(*a.tree, scans);
    std::size_t air = 0, differ = 0;
    for (auto it = a.tree->begin_leafs(); it != a.tree->end_leafs(); ++it) {
      if (it.getDepth() != a.tree->getTreeDepth()) continue;
      const octomap::OcTreeKey k = it.getKey();
      if (hits.count(k)) continue;
      ++air;
      const octomap::OcTreeNode* n = b.tree->search(k);
      if (n == nullptr || std::abs(n->getLogOdds() - it->getLogOdds()) > 1e-6f) ++differ;
    }
    qInfo("%zu air voxels at full depth, %zu differ", air, differ);
    QVERIFY(air > 10000);
    QCOMPARE(differ, std::size_t{0});
  }

  void steepRaysStillFree() {
    // After the grazing scans, 40 scans of rays from below pass through the underside at
    // x in [10, 12] m and end 2 m above it (a gap in the deck): they free it there.
    std::vector<Scan> scans = grazingScans();
    OccupancyFusion fusion(params(1.0));
    occupancy_detail::GrazingGuard guard(fusion.tree(),
                                         {.fine_cell_m = 0.24, .coarse_cell_m = 0.96});
    for (const Scan& s : scans) guard.add(s.points);
    guard.finish();
    fusion.useGrazingGuard(&guard);
    for (const Scan& s : scans) fusion.insertScan(s.points, s.origin);
    Scan gap;
    gap.origin = Eigen::Vector3d(11.0, 0.0, 0.65);
    // Rays converge on the origin: ends over x in [8, 14], y in [-3, 3] cross the
    // underside over x in [10, 12], y in [-1, 1].
    for (float x = 8.f; x <= 14.f; x += 0.04f)
      for (float y = -3.f; y <= 3.f; y += 0.04f) gap.points.emplace_back(x, y, 3.65f);
    for (int r = 0; r < 40; ++r) fusion.insertScan(gap.points, gap.origin);
    const octomap::OcTree& tree = fusion.tree();
    std::size_t n = 0, occ = 0;
    for (float x = 10.3f; x <= 11.7f; x += 0.08f)
      for (float y = -0.7f; y <= 0.7f; y += 0.08f) {
        const octomap::OcTreeNode* node = tree.search(x, y, kUnderside);
        if (node == nullptr) continue;
        ++n;
        if (tree.isNodeOccupied(node)) ++occ;
      }
    qInfo("underside voxels above the gap: %zu known, %zu still occupied", n, occ);
    QVERIFY(n > 100);
    QVERIFY(occ <= n / 20);
  }
};

QTEST_GUILESS_MAIN(TestGrazingRule)
#include "test_grazing_rule.moc"
