// Exports: occupiedCentres against OctoMap's own isNodeOccupied on every voxel;
// occupancy.bt re-read with octomap::OcTree::readBinary (same occupied voxels);
// occupancy.ply re-read with an independent minimal PLY parser written here (header
// and binary little-endian floats), probabilities compared with the tree; readOccupancyPly
// (what the GUI reads) gives back what the writer wrote, in binary and ASCII, and names
// file and record for a truncated file, a cloud without probability, a probability out
// of range.
#include <octomap/OcTree.h>

#include <QtTest/QtTest>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "core/common/error.hpp"
#include "core/io/ply.hpp"
#include "core/occupancy/occupancy_export.hpp"
#include "core/occupancy/occupancy_fusion.hpp"
#include "core/occupancy/octree_io.hpp"
#include "tests/common/synthetic_scene.hpp"
#include "tests/common/test_support.hpp"
#include "tests/occupancy/tree_compare.hpp"

using namespace wl;

namespace {

std::unique_ptr<octomap::OcTree> smallTree() {
  test::SyntheticScanOptions opt;
  opt.scans = 4;
  opt.channels = 16;
  opt.azimuth_steps = 500;
  const auto set = test::makeSyntheticScans(opt);
  OccupancyParams p;
  p.voxel_size_m = 0.1;
  p.max_range_m = 30;
  p.prob_miss = 0.4;  // OctoMap's own, the figures below were measured with it
  return fuseOccupancy(set.dense, set.scans, p).tree;
}

struct PlyVertices {
  std::vector<std::string> props;
  std::vector<std::vector<float>> rows;
};

// Independent reader: "element vertex N", float properties only, binary_little_endian.
PlyVertices readFloatPly(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  std::getline(in, line);
  if (line != "ply") throw std::runtime_error("not a PLY");
  PlyVertices v;
  std::size_t n = 0;
  bool in_vertex = false, binary = false;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string w;
    ls >> w;
    if (w == "format") {
      std::string f;
      ls >> f;
      binary = f == "binary_little_endian";
    } else if (w == "element") {
      std::string name;
      ls >> name;
      in_vertex = name == "vertex";
      if (in_vertex) ls >> n;
    } else if (w == "property" && in_vertex) {
      std::string type, name;
      ls >> type >> name;
      if (type != "float" && type != "float32") throw std::runtime_error("non-float property");
      v.props.push_back(name);
    } else if (w == "end_header") {
      break;
    }
  }
  if (!binary) throw std::runtime_error("not binary little endian");
  v.rows.assign(n, std::vector<float>(v.props.size()));
  for (auto& r : v.rows) in.read(reinterpret_cast<char*>(r.data()), std::streamsize(r.size() * 4));
  if (!in) throw std::runtime_error("truncated");
  return v;
}

// n voxels on a 10-wide grid with probabilities rising from 0.5 to 0.97.
wl::OccupiedVoxels someVoxels(std::size_t n) {
  wl::OccupiedVoxels v;
  v.voxel_size_m = 0.1;
  for (std::size_t i = 0; i < n; ++i) {
    v.centres.points.emplace_back(0.1f * static_cast<float>(i % 10),
                                  0.1f * static_cast<float>(i / 10), 0.05f);
    v.probability.push_back(0.5f + 0.47f * static_cast<float>(i) / static_cast<float>(n));
  }
  return v;
}

}  // namespace

class TestOccupancyExport : public QObject {
  Q_OBJECT

 private slots:
  void occupiedCentresMatchIsNodeOccupied() {
    auto tree = smallTree();
    for (double threshold : {0.5, 0.7, 0.9}) {
      tree->setOccupancyThres(threshold);
      const auto expected = test::occupiedVoxelKeys(*tree);  // via OctoMap's isNodeOccupied
      const OccupiedVoxels v = occupiedCentres(*tree, threshold);
      QCOMPARE(v.centres.size(), expected.size());
      QCOMPARE(v.probability.size(), v.centres.size());
      for (std::size_t i = 0; i < v.centres.size(); ++i) {
        const Eigen::Vector3f& c = v.centres.points[i];
        const octomap::OcTreeKey k = tree->coordToKey(c.x(), c.y(), c.z());
        QVERIFY(expected.count({k[0], k[1], k[2]}) == 1);
        const octomap::OcTreeNode* n = tree->search(k);
        QVERIFY(n != nullptr);
        // float probability of a float log-odds: 1e-6 relative is float rounding.
        QVERIFY(std::abs(v.probability[i] - float(n->getOccupancy())) < 1e-6f);
        QVERIFY(v.probability[i] >= float(threshold) - 1e-6f);
      }
      qInfo("threshold %.2f: %zu occupied voxels", threshold, v.centres.size());
    }
    // A higher threshold gives a subset, and the tree was not re-fused (same size).
    const std::size_t nodes = tree->size();
    const auto low = occupiedCentres(*tree, 0.55), high = occupiedCentres(*tree, 0.9);
    QVERIFY(high.centres.size() < low.centres.size());
    QVERIFY(high.centres.size() > 0);
    QCOMPARE(tree->size(), nodes);
    QVERIFY_THROWS_EXCEPTION(UsageError, occupiedCentres(*tree, 1.0));
  }

  void btRoundTripKeepsOccupiedSet() {
    auto tree = smallTree();
    const auto dir = test::scratchDir("occupancy_bt");
    for (double threshold : {0.5, 0.8}) {
      const auto file = dir / "occupancy.bt";
      const double saved = tree->getOccupancyThres();
      writeOccupancyBt(file, *tree, threshold);
      QCOMPARE(tree->getOccupancyThres(), saved);  // restored after writing
      octomap::OcTree back(0.1);
      QVERIFY(back.readBinary(file.string()));
      QCOMPARE(back.getResolution(), tree->getResolution());
      tree->setOccupancyThres(threshold);
      const auto expected = test::occupiedVoxelKeys(*tree);
      tree->setOccupancyThres(saved);
      const auto got = test::occupiedVoxelKeys(back);
      QVERIFY(!expected.empty());
      QCOMPARE(got.size(), expected.size());
      QVERIFY(got == expected);
    }
    // No temporary left behind.
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      (void)e;
      ++files;
    }
    QCOMPARE(files, 1);
  }

  void plyHasCentresAndProbability() {
    auto tree = smallTree();
    const auto v = occupiedCentres(*tree, 0.6);
    const auto file = test::scratchDir("occupancy_ply") / "occupancy.ply";
    writeOccupancyPly(file, v);
    const PlyVertices back = readFloatPly(file);
    QCOMPARE(back.props, (std::vector<std::string>{"x", "y", "z", "probability"}));
    QCOMPARE(back.rows.size(), v.centres.size());
    for (std::size_t i = 0; i < back.rows.size(); ++i) {
      QCOMPARE(back.rows[i][0], v.centres.points[i].x());
      QCOMPARE(back.rows[i][3], v.probability[i]);
      const octomap::OcTreeNode* n =
          tree->search(double(back.rows[i][0]), double(back.rows[i][1]), double(back.rows[i][2]));
      QVERIFY(n != nullptr && tree->isNodeOccupied(n));
    }
  }

  void occupancyPlyReadsBackWhatCoreWrote() {
    const auto dir = wl::test::scratchDir("occupancy_ply_read");
    const wl::OccupiedVoxels v = someVoxels(250);
    wl::writeOccupancyPly(dir / "bin.ply", v);  // core/occupancy's writer (binary LE)
    wl::PlyCloudExtras extras;
    extras.float_props.emplace_back("probability", &v.probability);
    wl::writePlyCloud(dir / "ascii.ply", v.centres, extras, wl::PlyEncoding::Ascii);
    for (const char* f : {"bin.ply", "ascii.ply"}) {
      const wl::OccupiedVoxels r = wl::readOccupancyPly(dir / f);
      QCOMPARE(r.probability.size(), v.probability.size());
      for (std::size_t i = 0; i < v.probability.size(); ++i) {
        // ASCII holds 9 significant digits (%.9g): float round-trips exactly.
        QCOMPARE(r.probability[i], v.probability[i]);
        QCOMPARE(r.centres.points[i], v.centres.points[i]);
      }
    }
  }

  void badOccupancyPlyNamesFileAndRecord() {
    const auto dir = wl::test::scratchDir("occupancy_ply_bad");
    const wl::OccupiedVoxels v = someVoxels(100);
    wl::writeOccupancyPly(dir / "good.ply", v);
    // Truncated: cut the last record in half.
    std::filesystem::copy_file(dir / "good.ply", dir / "cut.ply");
    std::filesystem::resize_file(dir / "cut.ply", std::filesystem::file_size(dir / "good.ply") - 8);
    try {
      wl::readOccupancyPly(dir / "cut.ply");
      QFAIL("a truncated occupancy.ply was accepted");
    } catch (const wl::InputError& e) {
      QVERIFY(e.file() == dir / "cut.ply");
      QVERIFY(e.record().has_value());
      QCOMPARE(*e.record(), std::uint64_t{99});  // 99 complete records
    }
    // A cloud without probability (map.ply is not an occupancy grid).
    wl::writePlyCloud(dir / "map.ply", v.centres);
    try {
      wl::readOccupancyPly(dir / "map.ply");
      QFAIL("a PLY without probability was accepted");
    } catch (const wl::InputError& e) {
      QVERIFY(QString::fromStdString(e.reason()).contains("probability"));
    }
    // A probability outside [0, 1], record 3.
    {
      std::ofstream f(dir / "range.ply");
      f << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
           "property float z\nproperty float probability\nend_header\n"
           "0 0 0 0.6\n1 0 0 0.7\n2 0 0 0.8\n3 0 0 1.5\n";
    }
    try {
      wl::readOccupancyPly(dir / "range.ply");
      QFAIL("probability 1.5 was accepted");
    } catch (const wl::InputError& e) {
      QCOMPARE(*e.record(), std::uint64_t{3});
      QVERIFY(e.byteOffset().has_value());
    }
    // A header claiming 10^12 voxels (16 TB of centres and probabilities) over a few
    // bytes, in both encodings: refused from the sizes, before anything is allocated.
    for (const char* format : {"ascii", "binary_little_endian"}) {
      const auto file = dir / (std::string("huge_") + format + ".ply");
      {
        std::ofstream f(file, std::ios::binary);
        f << "ply\nformat " << format << " 1.0\nelement vertex 1000000000000\n"
          << "property float x\nproperty float y\nproperty float z\n"
             "property float probability\nend_header\n0 0 0 0.5\n";
      }
      try {
        wl::readOccupancyPly(file);
        QFAIL("a header claiming 10^12 voxels was accepted");
      } catch (const wl::InputError& e) {
        QVERIFY(e.file() == file);
        QVERIFY2(QString::fromStdString(e.reason()).contains("truncated"), e.what());
      }
    }
  }

  // tree.ot round trip (writeOcTreeFile / readOcTreeFile) is the same tree node for node,
  // and countOcTree counts what OctoMap's own iteration gives, pruned cubes expanded.
  void treeFileRoundTripAndCounts() {
    octomap::OcTree tree(0.1);
    // An 8 x 8 x 8 block of occupied voxels aligned to an octant (prunes into one leaf)
    // and 10 free voxels on a line; coordinates at voxel centres.
    auto centre = [](int i) { return 0.1f * float(i) + 0.05f; };
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j)
        for (int k = 0; k < 8; ++k)
          tree.updateNode(octomap::point3d(centre(i), centre(j), centre(k)), true);
    for (int i = 0; i < 10; ++i)
      tree.updateNode(octomap::point3d(centre(i), centre(50), centre(10)), false);
    tree.updateInnerOccupancy();
    tree.prune();
    const auto file = test::scratchDir("octree_io") / "tree.ot";
    writeOcTreeFile(file, tree);
    const std::unique_ptr<octomap::OcTree> back = readOcTreeFile(file);
    QVERIFY(*back == tree);
    const OcTreeCounts c = countOcTree(tree);
    QCOMPARE(c.leaves, std::uint64_t(tree.getNumLeafNodes()));
    std::uint64_t known = 0, occupied = 0;
    for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
      const std::uint64_t n = std::uint64_t{1} << (3 * (tree.getTreeDepth() - it.getDepth()));
      known += n;
      if (tree.isNodeOccupied(*it)) occupied += n;
    }
    QCOMPARE(c.known_voxels, known);
    QCOMPARE(c.occupied_voxels, occupied);
    QVERIFY(c.known_voxels > c.leaves);  // the block was pruned into a larger cube
    QCOMPARE(c.known_voxels, std::uint64_t(8 * 8 * 8 + 10));
    QCOMPARE(c.occupied_voxels, std::uint64_t(8 * 8 * 8));
    // Not a tree file: refused with the file named.
    std::ofstream(file.parent_path() / "bad.ot") << "# not octomap\n";
    QVERIFY_THROWS_EXCEPTION(InputError, readOcTreeFile(file.parent_path() / "bad.ot"));
  }
};

QTEST_APPLESS_MAIN(TestOccupancyExport)
#include "test_occupancy_export.moc"
