// waterline-cli export (docs/cli.md "export"): every output of a result folder in every
// format its --what allows, each file re-read by a reader that is not the writer's: PCL
// for PLY and PCD clouds, OctoMap for .bt, the specification-table reader of
// las_test_reader.hpp for LAS, and parsers written here for OBJ, binary STL, TUM and CSV.
// Counts and coordinates must match the result's files to the format's precision; the
// side file names the frame; wrong extensions are exit 2, a missing output exit 3, and no
// file is left behind by a refused export.
#include <octomap/OcTree.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <QtTest/QtTest>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/io/ply.hpp"
#include "core/io/tum.hpp"
#include "core/occupancy/occupancy_export.hpp"
#include "las_test_reader.hpp"
#include "tests/common/cli_runner.hpp"
#include "tests/common/test_support.hpp"
#include "tests/eval/eval_fixtures.hpp"

using namespace wl;
namespace fs = std::filesystem;

namespace {

fs::path g_result;
PointCloud g_dense;
TriangleMesh g_mesh;
Trajectory g_traj;
OccupiedVoxels g_vox;

QString q(const fs::path& p) { return QString::fromStdString(p.string()); }

test::CliRun exportTo(const char* what, const fs::path& out) {
  return test::runCli({"export", q(g_result), "--what", what, "--out", q(out)}, 60000);
}

nlohmann::json side(const fs::path& out) {
  std::ifstream in(out.string() + ".frame.json");
  return nlohmann::json::parse(in);
}

bool near(const Eigen::Vector3f& a, double x, double y, double z, double tol) {
  return std::abs(a.x() - x) <= tol && std::abs(a.y() - y) <= tol && std::abs(a.z() - z) <= tol;
}

}  // namespace

class TestCliExport : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    g_result = test::scratchDir("cli_export_result");
    for (int i = 0; i < 500; ++i) {
      g_dense.points.emplace_back(0.013f * i, -2.0f + 0.007f * i, 1.5f - 0.011f * i);
      g_dense.intensity.push_back(float(i % 100) / 99.0f);
      g_dense.source.push_back(i % 5 == 0 ? 1 : 0);
    }
    writePlyCloud(g_result / "dense.ply", g_dense);
    PointCloud map;
    for (std::size_t i = 0; i < g_dense.size(); i += 10) map.points.push_back(g_dense.points[i]);
    writePlyCloud(g_result / "map.ply", map);
    test::addQuad(g_mesh, {0, 0, 0}, {2, 0, 0}, {2, 3, 0}, {0, 3, 0}, 0);
    test::addQuad(g_mesh, {0, 0, 0}, {0, 3, 0}, {0, 3, 1.5f}, {0, 0, 1.5f}, 1);
    writePlyMesh(g_result / "mesh.ply", g_mesh);
    for (int k = 0; k < 20; ++k)
      g_traj.push_back(
          {0.1 * k, poseFromXyzRpyDeg({0.5 * k, 0.1 * k, -0.02 * k}, {2, -1, 3.0 * k})});
    writeTum(g_result / "trajectory.tum", g_traj);
    octomap::OcTree tree(0.1);
    for (int i = 0; i < 30; ++i)
      tree.updateNode(octomap::point3d(0.1f * i + 0.05f, 0.05f, 0.05f), true);
    tree.updateNode(octomap::point3d(5.05f, 5.05f, 5.05f), false);
    writeOccupancyBt(g_result / "occupancy.bt", tree, 0.5);
    g_vox = occupiedCentres(tree, 0.5);
    writeOccupancyPly(g_result / "occupancy.ply", g_vox);
  }

  void cloudsInEveryFormat() {
    const fs::path dir = test::scratchDir("cli_export_clouds");
    for (const char* ext : {".ply", ".pcd", ".las"}) {
      const fs::path out = dir / (std::string("dense") + ext);
      const test::CliRun r = exportTo("dense", out);
      QVERIFY2(r.code == 0, qPrintable(r.err));
      std::vector<Eigen::Vector3f> pts;
      if (std::string(ext) == ".las") {
        const test::LasFile l = test::load(out);
        for (const auto& p : test::points(l)) pts.emplace_back(p.x, p.y, p.z);
        // LAS stores 1 mm steps: coordinates to half of it.
        for (std::size_t i = 0; i < pts.size(); ++i)
          QVERIFY(near(g_dense.points[i], pts[i].x(), pts[i].y(), pts[i].z(), 0.0005 + 1e-6));
        QVERIFY(side(out).at("las").at("scale_m").get<double>() == 0.001);
      } else {
        pcl::PointCloud<pcl::PointXYZI> c;
        const int rc = std::string(ext) == ".ply" ? pcl::io::loadPLYFile(out.string(), c)
                                                  : pcl::io::loadPCDFile(out.string(), c);
        QCOMPARE(rc, 0);
        for (const auto& p : c) pts.emplace_back(p.x, p.y, p.z);
        for (std::size_t i = 0; i < pts.size(); ++i) {  // float32 in, float32 out: exact
          QCOMPARE(pts[i], g_dense.points[i]);
          QCOMPARE(c[i].intensity, g_dense.intensity[i]);
        }
      }
      QCOMPARE(pts.size(), g_dense.size());
      const nlohmann::json s = side(out);
      QCOMPARE(s.at("what").get<std::string>(), std::string("dense"));
      QCOMPARE(s.at("count").get<std::size_t>(), g_dense.size());
      QVERIFY(s.at("frame").get<std::string>().find("map frame") != std::string::npos);
    }
    QCOMPARE(exportTo("map", dir / "map.pcd").code, 0);
    pcl::PointCloud<pcl::PointXYZ> m;
    QCOMPARE(pcl::io::loadPCDFile((dir / "map.pcd").string(), m), 0);
    QCOMPARE(m.size(), std::size_t(50));
  }

  void meshAsPlyObjStl() {
    const fs::path dir = test::scratchDir("cli_export_mesh");
    for (const char* ext : {".obj", ".stl", ".ply"}) {
      const fs::path out = dir / (std::string("mesh") + ext);
      QCOMPARE(exportTo("mesh", out).code, 0);
      QCOMPARE(side(out).at("count").get<std::size_t>(), g_mesh.faceCount());
    }
    // OBJ: "v x y z" and "f a b c" (1-based, optionally a/b/c) lines.
    std::ifstream obj(dir / "mesh.obj");
    std::vector<Eigen::Vector3f> v;
    std::size_t faces = 0;
    for (std::string line; std::getline(obj, line);) {
      std::istringstream ls(line);
      std::string tag;
      ls >> tag;
      if (tag == "v") {
        float x, y, z;
        ls >> x >> y >> z;
        v.emplace_back(x, y, z);
      } else if (tag == "f") {
        std::string a;
        int n = 0;
        while (ls >> a) {
          const long idx = std::stol(a.substr(0, a.find('/')));
          QVERIFY(idx >= 1 && std::size_t(idx) <= v.size());
          ++n;
        }
        QCOMPARE(n, 3);
        ++faces;
      }
    }
    QCOMPARE(faces, g_mesh.faceCount());
    QCOMPARE(v.size(), g_mesh.vertexCount());
    for (std::size_t i = 0; i < v.size(); ++i)
      QVERIFY(near(g_mesh.vertices[i], v[i].x(), v[i].y(), v[i].z(), 1e-5));
    // Binary STL: 80-byte header, uint32 count, 50 bytes per triangle.
    const auto stl_size = fs::file_size(dir / "mesh.stl");
    QCOMPARE(stl_size, std::uintmax_t(84 + 50 * g_mesh.faceCount()));
    QCOMPARE(readPlyMesh(dir / "mesh.ply").faceCount(), g_mesh.faceCount());
  }

  void occupancyAsBtAndCentres() {
    const fs::path dir = test::scratchDir("cli_export_occupancy");
    QCOMPARE(exportTo("occupancy", dir / "grid.bt").code, 0);
    octomap::OcTree t(0.1);
    QVERIFY(t.readBinary((dir / "grid.bt").string()));
    std::size_t occupied = 0;
    for (auto it = t.begin_leafs(); it != t.end_leafs(); ++it) occupied += t.isNodeOccupied(*it);
    QCOMPARE(occupied, std::size_t(30));
    QCOMPARE(exportTo("occupancy", dir / "grid.las").code, 0);
    const auto pts = test::points(test::load(dir / "grid.las"));
    QCOMPARE(pts.size(), g_vox.centres.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      QVERIFY(near(g_vox.centres.points[i], pts[i].x, pts[i].y, pts[i].z, 0.0005 + 1e-6));
      QVERIFY(std::abs(pts[i].intensity - g_vox.probability[i] * 65535.0) <= 0.5 + 1e-3);
    }
    QCOMPARE(exportTo("occupancy", dir / "grid.ply").code, 0);
    QCOMPARE(readOccupancyPly(dir / "grid.ply").probability, g_vox.probability);
  }

  void trajectoryAsTumAndCsv() {
    const fs::path dir = test::scratchDir("cli_export_trajectory");
    QCOMPARE(exportTo("trajectory", dir / "t.tum").code, 0);
    QCOMPARE(exportTo("trajectory", dir / "t.csv").code, 0);
    std::ifstream csv(dir / "t.csv");
    std::string line;
    std::getline(csv, line);
    QCOMPARE(line, std::string("t_s,x_m,y_m,z_m,qx,qy,qz,qw,roll_deg,pitch_deg,yaw_deg"));
    std::size_t rows = 0;
    while (std::getline(csv, line)) {
      std::vector<double> f;
      std::istringstream ls(line);
      for (std::string cell; std::getline(ls, cell, ',');) f.push_back(std::stod(cell));
      QCOMPARE(f.size(), std::size_t(11));
      const StampedPose& sp = g_traj[rows];
      QVERIFY(std::abs(f[0] - sp.t) < 1e-9);
      QVERIFY((Eigen::Vector3d(f[1], f[2], f[3]) - sp.pose.translation()).norm() < 1e-6);
      QVERIFY(std::abs(f[8] - 2) < 1e-4 && std::abs(f[9] + 1) < 1e-4);
      QVERIFY(std::abs(f[10] - 3.0 * double(rows)) < 1e-4);
      ++rows;
    }
    QCOMPARE(rows, g_traj.size());
    std::ifstream tum(dir / "t.tum");
    std::size_t poses = 0;
    while (std::getline(tum, line)) poses += !line.empty() && line[0] != '#';
    QCOMPARE(poses, g_traj.size());
  }

  void refusals() {
    const fs::path dir = test::scratchDir("cli_export_refused");
    test::CliRun r = exportTo("mesh", dir / "mesh.las");
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains(".obj") && r.err.contains(".las"), qPrintable(r.err));
    QCOMPARE(exportTo("trajectory", dir / "t.ply").code, 2);
    QCOMPARE(exportTo("dense", dir / "noext").code, 2);
    r = test::runCli({"export", q(dir / "absent"), "--what", "mesh", "--out", q(dir / "m.ply")});
    QCOMPARE(r.code, 3);
    const fs::path empty = test::scratchDir("cli_export_empty_result");
    r = test::runCli({"export", q(empty), "--what", "dense", "--out", q(dir / "d.ply")});
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains("dense.ply"), qPrintable(r.err));
    QVERIFY(fs::is_empty(dir));  // nothing half-written, no side file
  }
};

QTEST_GUILESS_MAIN(TestCliExport)
#include "test_cli_export.moc"
