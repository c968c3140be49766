// Connected components of voxel sets (core/occupancy/voxel_components): checked against a
// brute-force reference (every pair of voxels compared, flood fill) on random sparse
// sets for reach 1, 2 and 3, plus hand-made cases: 26-connectivity (corner neighbours
// join, a gap of one voxel does not at reach 1 but does at reach 2), duplicates, and
// keepLargeComponents dropping exactly the voxels of small components.
#include <QtTest/QtTest>
#include <algorithm>
#include <cstdlib>
#include <random>

#include "core/common/error.hpp"
#include "core/occupancy/voxel_components.hpp"

using namespace wl;

namespace {

struct V {
  int x, y, z;
};

std::vector<std::uint64_t> pack(const std::vector<V>& vs) {
  std::vector<std::uint64_t> k;
  for (const V& v : vs)
    k.push_back(packOcTreeKey(std::uint16_t(v.x), std::uint16_t(v.y), std::uint16_t(v.z)));
  return k;
}

// O(N^2) flood fill: the component sizes per voxel, as a reference.
std::vector<std::size_t> referenceSizes(const std::vector<V>& vs, int reach) {
  const std::size_t n = vs.size();
  std::vector<int> label(n, -1);
  std::vector<std::size_t> size_of_label;
  for (std::size_t s = 0; s < n; ++s) {
    if (label[s] >= 0) continue;
    const int l = int(size_of_label.size());
    size_of_label.push_back(0);
    std::vector<std::size_t> stack{s};
    label[s] = l;
    while (!stack.empty()) {
      const std::size_t a = stack.back();
      stack.pop_back();
      ++size_of_label[std::size_t(l)];
      for (std::size_t b = 0; b < n; ++b)
        if (label[b] < 0 && std::abs(vs[a].x - vs[b].x) <= reach &&
            std::abs(vs[a].y - vs[b].y) <= reach && std::abs(vs[a].z - vs[b].z) <= reach) {
          label[b] = l;
          stack.push_back(b);
        }
    }
  }
  std::vector<std::size_t> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = size_of_label[std::size_t(label[i])];
  return out;
}

}  // namespace

class TestVoxelComponents : public QObject {
  Q_OBJECT
 private slots:
  void handMadeCases() {
    // A corner neighbour joins at reach 1; a one-voxel gap only at reach 2.
    const std::vector<V> vs = {{10, 10, 10}, {11, 11, 11}, {13, 11, 11}, {40, 40, 40}};
    const VoxelComponents c1 = voxelComponents(pack(vs), 1);
    QCOMPARE(c1.label[0], c1.label[1]);
    QVERIFY(c1.label[2] != c1.label[1]);
    QCOMPARE(c1.component_size.size(), std::size_t(3));
    const VoxelComponents c2 = voxelComponents(pack(vs), 2);
    QCOMPARE(c2.label[2], c2.label[0]);
    QCOMPARE(c2.component_size[c2.label[0]], std::uint32_t(3));
    QCOMPARE(c2.component_size[c2.label[3]], std::uint32_t(1));
    // Duplicates join and count once each.
    const VoxelComponents d = voxelComponents(pack({{5, 5, 5}, {5, 5, 5}}), 1);
    QCOMPARE(d.component_size.size(), std::size_t(1));
    QCOMPARE(d.component_size[0], std::uint32_t(2));
    // Keys at the edge of the 16-bit range do not wrap around.
    const VoxelComponents e =
        voxelComponents(pack({{0, 0, 0}, {65535, 0, 0}, {0, 65535, 65535}}), 1);
    QCOMPARE(e.component_size.size(), std::size_t(3));
    bool threw = false;
    try {
      voxelComponents(pack(vs), 0);
    } catch (const UsageError&) {
      threw = true;
    }
    QVERIFY(threw);
  }

  void matchesBruteForce_data() {
    QTest::addColumn<int>("reach");
    QTest::newRow("reach 1") << 1;
    QTest::newRow("reach 2") << 2;
    QTest::newRow("reach 3") << 3;
  }
  void matchesBruteForce() {
    QFETCH(int, reach);
    std::mt19937 rng(7);
    // 600 voxels in a 30^3 box: sparse enough for many components of every size.
    std::uniform_int_distribution<int> u(100, 129);
    std::vector<V> vs(600);
    for (V& v : vs) v = {u(rng), u(rng), u(rng)};
    const std::vector<std::uint64_t> keys = pack(vs);
    const VoxelComponents c = voxelComponents(keys, reach);
    const std::vector<std::size_t> ref = referenceSizes(vs, reach);
    std::size_t total = 0;
    for (std::uint32_t s : c.component_size) total += s;
    QCOMPARE(total, vs.size());
    for (std::size_t i = 0; i < vs.size(); ++i)
      QCOMPARE(std::size_t(c.component_size[c.label[i]]), ref[i]);
    // Same label exactly when the reference puts them together (checked on pairs).
    for (std::size_t i = 0; i + 1 < vs.size(); i += 7)
      for (std::size_t j = i + 1; j < vs.size(); j += 5) {
        const bool together = std::abs(vs[i].x - vs[j].x) <= reach &&
                              std::abs(vs[i].y - vs[j].y) <= reach &&
                              std::abs(vs[i].z - vs[j].z) <= reach;
        if (together) QCOMPARE(c.label[i], c.label[j]);
      }
    std::vector<char> keep;
    const std::size_t dropped = keepLargeComponents(keys, 4, reach, keep);
    std::size_t expect = 0;
    for (std::size_t i = 0; i < vs.size(); ++i) {
      QCOMPARE(bool(keep[i]), ref[i] >= 4);
      expect += ref[i] < 4;
    }
    QCOMPARE(dropped, expect);
    QVERIFY(dropped > 0 && dropped < vs.size());  // the set is a real test of both sides
    QCOMPARE(keepLargeComponents(keys, 1, reach, keep), std::size_t(0));
  }
};

QTEST_APPLESS_MAIN(TestVoxelComponents)
#include "test_voxel_components.moc"
