// core/pipeline stages occupancy, occupancy_export and mesh on a small
// synthetic scan folder (the quay of tests/mapping, 5 used scans):
// - the fused tree is identical to OctoMap's own insertPointCloud on dense.ply (read
//   here by an independent parser), each scan's rays from its trajectory.tum origin;
// - occupancy.bt re-opens with octomap::OcTree::readBinary and holds exactly the
//   occupied voxels of occupancy.ply, whose probabilities are all in [threshold, 1];
// - mesh.ply re-opens with our PLY reader, has faces, and normals face the sensors;
// - a threshold change re-runs only occupancy_export and mesh (StageRecord.cached);
// - `waterline-cli reconstruct --export obj,stl` files re-read by minimal parsers here;
// - cancellation inside the occupancy and mesh stages stops within a second.
// Registration accuracy is not tested here (tests/pipeline/test_pipeline does): every
// check compares stage outputs with each other or with OctoMap on the same input.
#include <octomap/OcTree.h>

#include <QtTest/QtTest>
#include <chrono>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "core/common/error.hpp"
#include "core/io/ply.hpp"
#include "core/io/tum.hpp"
#include "core/occupancy/octree_key.hpp"
#include "core/pipeline/occupancy_stage.hpp"
#include "core/pipeline/pipeline.hpp"
#include "tests/common/cli_runner.hpp"
#include "tests/common/synthetic_scene.hpp"
#include "tests/common/test_support.hpp"
#include "tests/occupancy/tree_compare.hpp"

using namespace wl;
namespace fs = std::filesystem;

namespace {

// --- Independent minimal readers (no code shared with core/io) ---

// Vertex properties of a binary little-endian PLY (float, uchar, uint, int only).
std::map<std::string, std::vector<double>> readPlyVertices(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  std::size_t n = 0;
  std::vector<std::pair<std::string, std::string>> props;  // type, name
  bool in_vertex = false;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream ls(line);
    std::string w;
    ls >> w;
    if (w == "format" && line.find("binary_little_endian") == std::string::npos)
      throw std::runtime_error("not binary little endian: " + file.string());
    if (w == "element") {
      std::string what;
      ls >> what;
      in_vertex = what == "vertex";
      if (in_vertex) ls >> n;
    } else if (w == "property" && in_vertex) {
      std::string type, name;
      ls >> type >> name;
      props.emplace_back(type, name);
    }
  }
  std::map<std::string, std::vector<double>> out;
  for (const auto& [t, name] : props) out[name].reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    for (const auto& [t, name] : props) {
      double v = 0;
      if (t == "float") {
        float f;
        in.read(reinterpret_cast<char*>(&f), 4);
        v = f;
      } else if (t == "uchar") {
        unsigned char c;
        in.read(reinterpret_cast<char*>(&c), 1);
        v = c;
      } else if (t == "uint" || t == "int") {
        std::uint32_t u;
        in.read(reinterpret_cast<char*>(&u), 4);
        v = t == "uint" ? double(u) : double(std::int32_t(u));
      } else {
        throw std::runtime_error("property type " + t + " not handled by the test reader");
      }
      out[name].push_back(v);
    }
  if (!in) throw std::runtime_error("truncated: " + file.string());
  return out;
}

struct SimpleMesh {
  std::vector<Eigen::Vector3f> v;
  std::vector<std::array<int, 3>> f;
};

// "v x y z" and "f a b c" / "f a//a ..." / "f a/t/n ..." (1-based) of a Wavefront OBJ.
SimpleMesh readObj(const fs::path& file) {
  SimpleMesh m;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      Eigen::Vector3f p;
      ls >> p.x() >> p.y() >> p.z();
      m.v.push_back(p);
    } else if (tag == "f") {
      std::array<int, 3> f{};
      for (int& i : f) {
        std::string tok;
        ls >> tok;
        i = std::stoi(tok.substr(0, tok.find('/'))) - 1;
      }
      m.f.push_back(f);
    }
  }
  return m;
}

// Binary STL: triangles as three corners each.
std::vector<std::array<Eigen::Vector3f, 3>> readStl(const fs::path& file,
                                                    std::vector<Eigen::Vector3f>* normals) {
  std::ifstream in(file, std::ios::binary);
  char header[80];
  std::uint32_t n = 0;
  in.read(header, 80);
  in.read(reinterpret_cast<char*>(&n), 4);
  std::vector<std::array<Eigen::Vector3f, 3>> tris(n);
  for (auto& t : tris) {
    float rec[12];
    std::uint16_t attr;
    in.read(reinterpret_cast<char*>(rec), sizeof rec);
    in.read(reinterpret_cast<char*>(&attr), 2);
    normals->emplace_back(rec[0], rec[1], rec[2]);
    for (int c = 0; c < 3; ++c) t[c] = {rec[3 + 3 * c], rec[4 + 3 * c], rec[5 + 3 * c]};
  }
  if (!in) throw std::runtime_error("truncated: " + file.string());
  return tris;
}

// Occupied voxels of a tree read from a .bt file (pruned leaves expanded).
std::uint64_t occupiedVoxelCount(const octomap::OcTree& t) {
  std::uint64_t n = 0;
  for (auto it = t.begin_leafs(), end = t.end_leafs(); it != end; ++it)
    if (t.isNodeOccupied(*it)) n += std::uint64_t{1} << (3 * (t.getTreeDepth() - it.getDepth()));
  return n;
}

const StageRecord& stageOf(const ReconstructResult& r, const std::string& name) {
  for (const auto& s : r.stages)
    if (s.name == name) return s;
  throw Error("stage " + name + " missing");
}

bool noTempFiles(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return false;
  return true;
}

int runCli(const QStringList& args) { return test::runCli(args, 120000).code; }
QString q(const fs::path& p) { return QString::fromStdString(p.string()); }

// Small and quick: 10 cm voxels, returns beyond 12 m left out of the dense cloud (OctoMap's
// own insertion, the reference below, is single-threaded and slow on long rays).
void setQuickParameters(ParameterSet& p) {
  p.set("voxel_m", 0.1);
  p.set("dense_max_range_m", 12.0);
  p.set("max_range_m", 12.0);
  p.set("poisson_depth", 8);
}

// OctoMap's own update of a result folder's dense.ply, scan by scan (insertPointCloud
// from the origin of its trajectory row, rays cut at 12 m), with the table's prob_hit,
// prob_miss and clamping (prob_miss is not OctoMap's default): the reference the fused
// tree is compared with. hits: the voxels that hold a dense point.
struct OctoMapReference {
  octomap::OcTree tree{0.1};
  octomap::KeySet hits;
  std::size_t points = 0;
  bool rows_in_trajectory = true;  // every dense point's scan row has a trajectory pose
};

std::unique_ptr<OctoMapReference> fuseWithOctoMap(const fs::path& out_dir) {
  auto ref = std::make_unique<OctoMapReference>();
  const auto dense = readPlyVertices(out_dir / "dense.ply");
  const Trajectory traj = readTum(out_dir / "trajectory.tum");
  const std::vector<double>&x = dense.at("x"), &y = dense.at("y"), &z = dense.at("z");
  const std::vector<double>& scan = dense.at("scan");
  const ParameterSet defaults;
  ref->tree.setProbHit(defaults.getDouble("prob_hit"));
  ref->tree.setProbMiss(defaults.getDouble("prob_miss"));
  ref->tree.setClampingThresMin(defaults.getDouble("clamp_min"));
  ref->tree.setClampingThresMax(defaults.getDouble("clamp_max"));
  ref->points = x.size();
  for (std::size_t i = 0; i < x.size();) {
    const std::size_t row = std::size_t(scan[i]);
    if (row >= traj.size()) {
      ref->rows_in_trajectory = false;
      return ref;
    }
    octomap::Pointcloud cloud;
    for (; i < x.size() && std::size_t(scan[i]) == row; ++i) {
      cloud.push_back(float(x[i]), float(y[i]), float(z[i]));
      ref->hits.insert(ref->tree.coordToKey(float(x[i]), float(y[i]), float(z[i])));
    }
    const Eigen::Vector3f org = traj[row].pose.translation().cast<float>();
    ref->tree.insertPointCloud(cloud, octomap::point3d(org.x(), org.y(), org.z()), 12.0, false,
                               false);
  }
  return ref;
}

}  // namespace

class TestOccupancyMesh : public QObject {
  Q_OBJECT
  fs::path scans_;

  ReconstructOptions options(const std::string& out_name) const {
    ReconstructOptions o;
    o.input = scans_;
    o.out_dir = test::scratchDir(out_name);
    o.mode = ReconstructMode::Offline;
    setQuickParameters(o.params);
    return o;
  }

 private slots:
  void initTestCase() {
    scans_ = test::scratchDir("occupancy_mesh_scans");
    test::writeSyntheticFolder(scans_, 41, {}, 15.0f);  // 4 s at 10 Hz: 5 scans at dt = 1 s
  }

  void grazingRuleOnlyKeepsHits() {
    // With the default grazing rule (docs/occupancy.md "Grazing rays") the fused tree
    // differs from OctoMap's update of the same dense cloud only at voxels that hold a
    // dense point (air is freed as before), and keeps at least as many of them occupied.
    const ReconstructOptions o = options("occupancy_mesh_grazing");
    const ReconstructResult r = reconstruct(o, Progress::null());
    const auto reference = fuseWithOctoMap(o.out_dir);
    QVERIFY(reference->rows_in_trajectory);
    const octomap::OcTree& ref = reference->tree;
    const octomap::KeySet& hits = reference->hits;
    const auto fused = loadOccupancyTree(stageOf(r, kStageOccupancy).dir);
    QVERIFY(r.report["stages"]["occupancy"]["guarded_voxels"].get<std::size_t>() > 0);
    std::size_t air = 0, hit_occ_ref = 0, hit_occ = 0;
    for (auto it = ref.begin_leafs(); it != ref.end_leafs(); ++it) {
      if (it.getDepth() != ref.getTreeDepth()) continue;
      const octomap::OcTreeKey k = it.getKey();
      const octomap::OcTreeNode* n = fused->search(k);
      QVERIFY(n != nullptr);
      if (hits.count(k)) {
        hit_occ_ref += ref.isNodeOccupied(&*it);
        hit_occ += fused->isNodeOccupied(n);
        continue;
      }
      ++air;
      QVERIFY2(std::abs(n->getLogOdds() - it->getLogOdds()) < 1e-6f, "an air voxel differs");
    }
    qInfo("%zu air voxels as OctoMap's; hit voxels occupied %zu (OctoMap's update) -> %zu", air,
          hit_occ_ref, hit_occ);
    QVERIFY(air > 10000);
    QVERIFY(hit_occ >= hit_occ_ref);
  }

  void occupancyAndMeshOutputs() {
    // The stage with the grazing rule off is OctoMap's update exactly (checked in 1.);
    // grazingRuleOnlyKeepsHits checks the default, with the rule.
    ReconstructOptions o = options("occupancy_mesh_outputs");
    o.params.set("grazing_clearance_voxels", 0.0);
    const fs::path& out = o.out_dir;
    const ReconstructResult r = reconstruct(o, Progress::null());
    for (const char* f : {"dense.ply", "occupancy.bt", "occupancy.ply", "mesh.ply", "report.json"})
      QVERIFY2(fs::exists(out / f), f);
    QVERIFY(noTempFiles(out));

    // 1. Fusion = OctoMap's insertPointCloud on dense.ply, scan by scan, each from the
    //    origin of its trajectory row. OcTree::operator== compares every node.
    const auto reference = fuseWithOctoMap(out);
    QVERIFY(reference->points > 10000);
    QVERIFY(reference->rows_in_trajectory);
    const octomap::OcTree& ref = reference->tree;
    const auto fused = loadOccupancyTree(stageOf(r, kStageOccupancy).dir);
    const test::TreeDiff diff = test::diffTrees(*fused, ref);
    QVERIFY2(*fused == ref, diff.first_problem.c_str());
    QCOMPARE(r.report["stages"]["occupancy"]["tree_nodes"].get<std::size_t>(), ref.size());

    // 2. occupancy.ply: every probability in [threshold, clamp_max] (the threshold is
    //    0.5; clamp_max 0.971), centres on the 10 cm voxel grid.
    const auto occ = readPlyVertices(out / "occupancy.ply");
    const std::vector<double>& prob = occ.at("probability");
    QVERIFY(prob.size() > 1000);
    for (double p : prob)
      QVERIFY2(p >= 0.5 - 1e-6 && p <= 0.971 + 1e-6, qPrintable(QString::number(p)));
    for (std::size_t i = 0; i < prob.size(); i += 97) {
      const double f = occ.at("x")[i] / 0.1 - 0.5;  // centre = (k + 0.5) v
      QVERIFY(std::abs(f - std::round(f)) < 1e-3);
    }
    QCOMPARE(r.report["stages"]["occupancy_export"]["occupied_voxels"].get<std::size_t>(),
             prob.size());

    // 3. occupancy.bt: OctoMap reads it back; its occupied voxels are occupancy.ply's.
    octomap::OcTree bt(0.5);
    QVERIFY(bt.readBinary((out / "occupancy.bt").string()));
    QVERIFY(bt.size() > 0);
    QCOMPARE(bt.getResolution(), 0.1);
    QCOMPARE(occupiedVoxelCount(bt), std::uint64_t(prob.size()));
    for (std::size_t i = 0; i < prob.size(); i += 31) {
      const octomap::OcTreeNode* n = bt.search(occ.at("x")[i], occ.at("y")[i], occ.at("z")[i]);
      QVERIFY(n && bt.isNodeOccupied(n));
    }

    // 4. mesh.ply (Poisson by default) re-opens and has faces near the occupied voxels.
    const TriangleMesh mesh = readPlyMesh(out / "mesh.ply");
    QVERIFY(mesh.faceCount() > 1000);
    QCOMPARE(r.report["stages"]["mesh"]["faces"].get<std::size_t>(), mesh.faceCount());
    QCOMPARE(r.report["stages"]["mesh"]["vertices"].get<std::size_t>(), mesh.vertexCount());
    Bounds3f ob;
    for (std::size_t i = 0; i < prob.size(); ++i)
      ob.extend(Eigen::Vector3f(occ.at("x")[i], occ.at("y")[i], occ.at("z")[i]));
    const Bounds3f mb = mesh.bounds();
    // Poisson is trimmed 2 leaf cells from the samples (leaf <= 0.3 m at depth 8 here).
    QVERIFY(((mb.min - ob.min).array() > -0.7f).all() && ((mb.max - ob.max).array() < 0.7f).all());

    // 5. report.json figures (docs/contract.md keys) for every stage that ran.
    for (const char* s : {"occupancy", "occupancy_export", "mesh"}) {
      QVERIFY2(r.report["stages"][s]["wall_s"].get<double>() > 0, s);
      QVERIFY2(r.report["stages"][s].contains("peak_rss_mb"), s);
    }
    QVERIFY(r.report["stages"]["occupancy"]["known_voxels"].get<double>() > double(prob.size()));
    // At P >= 0.5 every occupied voxel was hit, so its normal faces its own sensors.
    QCOMPARE(r.report["stages"]["mesh"]["orientation_fallbacks"].get<int>(), 0);
  }

  void normalsFaceTheSensors() {
    // The ground slab (top at z = -0.3 m) is only ever seen from above (sensor at z ~ 1 m):
    // its mesh normals must point up, for ball pivoting (normals = the oriented PCA
    // normals) on both mesher inputs.
    for (const std::string input : {"occupied_voxels", "filtered_dense"}) {
      ReconstructOptions o = options("occupancy_mesh_normals_" + input);
      o.params.set("mesher", "bpa");
      o.params.set("mesh_input", input);
      if (input == "filtered_dense")
        o.params.set("bpa_radii_m", nlohmann::json::array({0.3, 0.45}));
      const ReconstructResult r = reconstruct(o, Progress::null());
      const TriangleMesh m = readPlyMesh(o.out_dir / "mesh.ply");
      QVERIFY(m.faceCount() > 100);
      QVERIFY(m.vertex_normals.size() == m.vertexCount());
      // Ground vertices away from every box and pillar footprint (x in [1, 4], |y| < 3 of
      // the map frame, which is the first scan's sensor frame: the true sensor starts at
      // (0, 0, 1) pitched by 2.5 degrees, so the ground lies near z = -1.3).
      std::size_t ground = 0, up = 0;
      for (std::size_t i = 0; i < m.vertexCount(); ++i) {
        const Eigen::Vector3f& v = m.vertices[i];
        if (v.x() < 1 || v.x() > 4 || std::abs(v.y()) > 3 || v.z() > -0.8) continue;
        ++ground;
        if (m.vertex_normals[i].z() > 0.5f) ++up;
      }
      QVERIFY2(ground > 50, qPrintable(QString("%1 ground vertices").arg(ground)));
      // Tolerance: at the slab's cut edges and its two-voxel thickness a few PCA normals
      // tilt; 90 % up is far from the 50 % an unoriented sign would give.
      QVERIFY2(
          up > 0.9 * ground,
          qPrintable(
              QString("%1 of %2 up (%3)").arg(up).arg(ground).arg(QString::fromStdString(input))));
      QCOMPARE(r.report["stages"]["mesh"]["mesh_input"].get<std::string>(), input);
    }
  }

  void thresholdChangeRerunsOnlyExportAndMesh() {
    ReconstructOptions o = options("occupancy_mesh_cache");
    o.params.set("mesher", "bpa");
    const ReconstructResult a = reconstruct(o, Progress::null());
    for (const auto& s : a.stages) QVERIFY2(!s.cached, s.name.c_str());
    const std::size_t occupied_a =
        a.report["stages"]["occupancy_export"]["occupied_voxels"].get<std::size_t>();

    o.params.set("occupancy_threshold", 0.7);
    const ReconstructResult b = reconstruct(o, Progress::null());
    for (const char* s : {"registration", "dense", "occupancy"}) QVERIFY2(stageOf(b, s).cached, s);
    for (const char* s : {"occupancy_export", "mesh"}) QVERIFY2(!stageOf(b, s).cached, s);
    const auto occ = readPlyVertices(o.out_dir / "occupancy.ply");
    QVERIFY(occ.at("probability").size() < occupied_a);
    for (double p : occ.at("probability")) QVERIFY(p >= 0.7 - 1e-6);

    const ReconstructResult c = reconstruct(o, Progress::null());  // nothing changed
    for (const auto& s : c.stages) QVERIFY2(s.cached, s.name.c_str());

    o.params.set("mesher", "none");  // the mesh stage does not run; its output goes
    const ReconstructResult d = reconstruct(o, Progress::null());
    QVERIFY(std::none_of(d.stages.begin(), d.stages.end(),
                         [](const StageRecord& s) { return s.name == "mesh"; }));
    QVERIFY(stageOf(d, "occupancy_export").cached);
    QVERIFY(!fs::exists(o.out_dir / "mesh.ply") && fs::exists(o.out_dir / "occupancy.ply"));
    QVERIFY(noTempFiles(o.out_dir));
  }

  void cliExportsObjAndStl() {
    const fs::path out = test::scratchDir("occupancy_mesh_cli");
    const QStringList base{"reconstruct",
                           q(scans_),
                           "--out",
                           q(out),
                           "--mode",
                           "offline",
                           "--voxel",
                           "0.1",
                           "--dense-max-range-m",
                           "12",
                           "--max-range-m",
                           "12",
                           "--mesher",
                           "bpa"};
    QCOMPARE(runCli(base + QStringList{"--export", "obj,stl"}), 0);
    const TriangleMesh ply = readPlyMesh(out / "mesh.ply");
    QVERIFY(ply.faceCount() > 100);
    // OBJ: the same vertices (shortest round-trip decimal floats) and faces.
    const SimpleMesh obj = readObj(out / "mesh.obj");
    QCOMPARE(obj.v.size(), ply.vertexCount());
    QCOMPARE(obj.f.size(), ply.faceCount());
    for (std::size_t i = 0; i < obj.v.size(); ++i) QVERIFY(obj.v[i] == ply.vertices[i]);
    for (std::size_t i = 0; i < obj.f.size(); ++i)
      for (int c = 0; c < 3; ++c) QCOMPARE(obj.f[i][c], ply.faces[i][c]);
    // STL: one triangle per face with the same corners; unit normals along the winding.
    std::vector<Eigen::Vector3f> normals;
    const auto tris = readStl(out / "mesh.stl", &normals);
    QCOMPARE(tris.size(), ply.faceCount());
    for (std::size_t i = 0; i < tris.size(); ++i) {
      for (int c = 0; c < 3; ++c) QVERIFY(tris[i][c] == ply.vertices[ply.faces[i][c]]);
      const Eigen::Vector3f n = (tris[i][1] - tris[i][0]).cross(tris[i][2] - tris[i][0]);
      if (n.norm() > 1e-9f)
        QVERIFY(std::abs(normals[i].norm() - 1) < 1e-3f && normals[i].dot(n) > 0);
    }
    // Without --export the exports of the earlier run are removed (never stale).
    QCOMPARE(runCli(base), 0);
    QVERIFY(fs::exists(out / "mesh.ply") && !fs::exists(out / "mesh.obj") &&
            !fs::exists(out / "mesh.stl"));
    // Usage errors (exit 2): an unknown format; an export without a mesh.
    QCOMPARE(runCli(base + QStringList{"--export", "vrml"}), 2);
    QCOMPARE(
        runCli({"reconstruct", q(scans_), "--out", q(out), "--mesher", "none", "--export", "obj"}),
        2);
    QVERIFY(noTempFiles(out));
  }

  void damagedCacheFilesAreInputErrors() {
    const fs::path dir = test::scratchDir("occupancy_mesh_damaged");
    std::ofstream(dir / "tree.ot") << "# Octomap OcTree file\nid OcTree\nsize 10\nres 0.1\ndata\n";
    bool input_error = false;
    try {
      loadOccupancyTree(dir);  // header fine, no node data
    } catch (const InputError& e) {
      input_error = e.file() == dir / "tree.ot";
    }
    QVERIFY(input_error);
    ViewDirections d;
    d.emplace(packOcTreeKey(1, 2, 3), Eigen::Vector3f(0, 0, 1));
    writeViewDirections(dir / "v.bin", d);
    QVERIFY(readViewDirections(dir / "v.bin").at(packOcTreeKey(1, 2, 3)) ==
            Eigen::Vector3f(0, 0, 1));
    fs::resize_file(dir / "v.bin", fs::file_size(dir / "v.bin") - 1);
    QVERIFY_THROWS_EXCEPTION(InputError, readViewDirections(dir / "v.bin"));
  }

  void cancellationInOccupancyAndMesh() {
    for (const std::string when : {"occupancy", "mesh"}) {
      ReconstructOptions o = options("occupancy_mesh_cancel_" + when);
      o.params.set("mesher", "bpa");
      Progress progress;
      bool asked = false;
      std::chrono::steady_clock::time_point t_cancel;
      progress.setCallback([&](const std::string& stage, double f, const std::string&) {
        if (!asked && stage == when && f > 0.3) {
          asked = true;
          t_cancel = std::chrono::steady_clock::now();
          progress.cancel();  // the next report of the stage must throw
        }
      });
      bool cancelled = false;
      try {
        reconstruct(o, progress);
      } catch (const CancelledError&) {
        cancelled = true;
      }
      QVERIFY2(asked && cancelled, when.c_str());
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t_cancel).count();
      QVERIFY2(
          s < 1.0,
          qPrintable(
              QString("%1: stopped %2 s after cancel").arg(QString::fromStdString(when)).arg(s)));
      QVERIFY(noTempFiles(o.out_dir));
      QVERIFY(!fs::exists(o.out_dir / "report.json") && !fs::exists(o.out_dir / "mesh.ply"));
      if (when == "occupancy") QVERIFY(!fs::exists(o.out_dir / "occupancy.ply"));
    }
  }
};

QTEST_GUILESS_MAIN(TestOccupancyMesh)
#include "test_occupancy_mesh.moc"
