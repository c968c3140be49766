// Mesh exports (PLY through core/io, OBJ, binary STL) re-read by independent readers:
// small parsers written here from the format definitions, the io module's PLY reader,
// and, when installed, Open3D (/usr/bin/python3) as an outside reader.
#include <QProcess>
#include <QtTest/QtTest>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/io/mesh_obj.hpp"
#include "core/io/mesh_stl.hpp"
#include "core/io/ply.hpp"
#include "core/surface/mesh_cleanup.hpp"
#include "surface_samples.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;

namespace {

// An icosphere-like closed mesh with normals: a tetrahedron is enough for indices, but a
// real mesh exercises buffering; take a lat-long sphere.
TriangleMesh sphereMesh(int rings = 24, int sectors = 48) {
  TriangleMesh m;
  m.vertices.emplace_back(0.f, 0.f, 1.f);
  for (int i = 1; i < rings; ++i) {
    const double th = M_PI * i / rings;
    for (int j = 0; j < sectors; ++j) {
      const double ph = 2 * M_PI * j / sectors;
      m.vertices.emplace_back(float(std::sin(th) * std::cos(ph)),
                              float(std::sin(th) * std::sin(ph)), float(std::cos(th)));
    }
  }
  m.vertices.emplace_back(0.f, 0.f, -1.f);
  const int south = int(m.vertices.size()) - 1;
  auto id = [&](int ring, int s) { return 1 + (ring - 1) * sectors + (s % sectors); };
  for (int j = 0; j < sectors; ++j) m.faces.emplace_back(0, id(1, j), id(1, j + 1));
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      m.faces.emplace_back(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      m.faces.emplace_back(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  for (int j = 0; j < sectors; ++j)
    m.faces.emplace_back(south, id(rings - 1, j + 1), id(rings - 1, j));
  computeVertexNormals(m);
  return m;
}

struct ObjData {
  std::vector<Eigen::Vector3f> v, vn;
  std::vector<std::array<int, 3>> f, fn;  // 0-based
};

ObjData parseObj(const std::filesystem::path& file) {
  ObjData d;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v" || tag == "vn") {
      Eigen::Vector3f p;
      s >> p.x() >> p.y() >> p.z();
      (tag == "v" ? d.v : d.vn).push_back(p);
    } else if (tag == "f") {
      std::array<int, 3> f{}, fn{-1, -1, -1};
      for (int i = 0; i < 3; ++i) {
        std::string tok;
        s >> tok;
        const auto a = tok.find("//");
        f[std::size_t(i)] = std::stoi(tok.substr(0, a)) - 1;
        if (a != std::string::npos) fn[std::size_t(i)] = std::stoi(tok.substr(a + 2)) - 1;
      }
      std::string extra;
      if (s >> extra) throw std::runtime_error("OBJ face with more than 3 vertices");
      d.f.push_back(f);
      d.fn.push_back(fn);
    }
  }
  return d;
}

struct StlTriangle {
  Eigen::Vector3f n, a, b, c;
};

std::vector<StlTriangle> parseStl(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char header[80];
  in.read(header, 80);
  std::uint32_t count = 0;
  in.read(reinterpret_cast<char*>(&count), 4);
  std::vector<StlTriangle> t(count);
  for (auto& tri : t) {
    float f[12];
    std::uint16_t attr;
    in.read(reinterpret_cast<char*>(f), 48);
    in.read(reinterpret_cast<char*>(&attr), 2);
    tri.n = {f[0], f[1], f[2]};
    tri.a = {f[3], f[4], f[5]};
    tri.b = {f[6], f[7], f[8]};
    tri.c = {f[9], f[10], f[11]};
  }
  if (!in || in.peek() != std::char_traits<char>::eof())
    throw std::runtime_error("STL size mismatch");
  return t;
}

}  // namespace

class TestMeshExport : public QObject {
  Q_OBJECT
 private slots:
  void objRoundTrip() {
    const TriangleMesh m = sphereMesh();
    const auto file = test::scratchDir("export_obj") / "mesh.obj";
    writeObjMesh(file, m);
    const ObjData d = parseObj(file);
    QCOMPARE(d.v.size(), m.vertexCount());
    QCOMPARE(d.vn.size(), m.vertexCount());
    QCOMPARE(d.f.size(), m.faceCount());
    for (std::size_t i = 0; i < d.v.size(); ++i) {
      QCOMPARE(d.v[i], m.vertices[i]);  // shortest round-trip float formatting: exact
      QCOMPARE(d.vn[i], m.vertex_normals[i]);
    }
    for (std::size_t i = 0; i < d.f.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        QCOMPARE(d.f[i][std::size_t(k)], m.faces[i][k]);
        QCOMPARE(d.fn[i][std::size_t(k)], m.faces[i][k]);
      }
    // Without normals: plain "f a b c".
    TriangleMesh bare = m;
    bare.vertex_normals.clear();
    writeObjMesh(file, bare);
    const ObjData b = parseObj(file);
    QCOMPARE(b.vn.size(), std::size_t(0));
    QCOMPARE(b.fn[0][0], -1);
    // Atomic: no temporary file is left behind; the OBJ and its MTL only.
    QCOMPARE(std::distance(std::filesystem::directory_iterator(file.parent_path()), {}), 2L);
  }

  // The MTL beside the OBJ: every face under the material of its vertices' sources, each
  // material the OBJ uses defined there, faces in their original order.
  void objMaterials() {
    TriangleMesh m = sphereMesh();
    const auto dir = test::scratchDir("export_obj_mtl");
    auto materialsOf = [&](const std::filesystem::path& obj) {
      std::ifstream in(obj);
      std::vector<std::string> per_face;
      std::string line, current, mtllib;
      while (std::getline(in, line)) {
        std::istringstream s(line);
        std::string tag;
        s >> tag;
        if (tag == "mtllib") s >> mtllib;
        if (tag == "usemtl") s >> current;
        if (tag == "f") per_face.push_back(current);
      }
      std::set<std::string> defined;
      std::ifstream mtl(obj.parent_path() / mtllib);
      while (std::getline(mtl, line))
        if (line.rfind("newmtl ", 0) == 0) defined.insert(line.substr(7));
      for (const std::string& f : per_face)
        if (!defined.count(f)) throw std::runtime_error("material " + f + " not in " + mtllib);
      return per_face;
    };
    // No vertex sources: one grey material.
    writeObjMesh(dir / "plain.obj", m);
    for (const std::string& f : materialsOf(dir / "plain.obj"))
      QCOMPARE(f, std::string("structure"));
    // Sources: the lower half sonar. A face is sonar or lidar when its three vertices
    // agree, lidar_sonar across the boundary.
    m.vertex_source.resize(m.vertexCount());
    for (std::size_t i = 0; i < m.vertexCount(); ++i) m.vertex_source[i] = m.vertices[i].z() < 0;
    const std::filesystem::path mtl = writeObjMesh(dir / "mesh.obj", m);
    QCOMPARE(mtl, dir / "mesh.mtl");
    const std::vector<std::string> faces = materialsOf(dir / "mesh.obj");
    QCOMPARE(faces.size(), m.faceCount());
    std::map<std::string, int> count;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      int sonar = 0;
      for (int k = 0; k < 3; ++k) sonar += m.vertex_source[std::size_t(m.faces[i][k])];
      const char* want = sonar == 0 ? "lidar" : (sonar == 3 ? "sonar" : "lidar_sonar");
      QCOMPARE(faces[i], std::string(want));
      ++count[faces[i]];
    }
    QVERIFY(count["lidar"] > 0 && count["sonar"] > 0 && count["lidar_sonar"] > 0);
    // Geometry unchanged by the materials.
    QCOMPARE(parseObj(dir / "mesh.obj").f.size(), m.faceCount());
  }

  void stlRoundTrip() {
    const TriangleMesh m = sphereMesh();
    const auto file = test::scratchDir("export_stl") / "mesh.stl";
    writeStlMesh(file, m);
    const auto t = parseStl(file);
    QCOMPARE(t.size(), m.faceCount());
    QCOMPARE(std::filesystem::file_size(file), std::uintmax_t(84 + 50 * m.faceCount()));
    for (std::size_t i = 0; i < t.size(); ++i) {
      const auto& f = m.faces[i];
      QCOMPARE(t[i].a, m.vertices[std::size_t(f[0])]);
      QCOMPARE(t[i].b, m.vertices[std::size_t(f[1])]);
      QCOMPARE(t[i].c, m.vertices[std::size_t(f[2])]);
      const Eigen::Vector3f n = (t[i].b - t[i].a).cross(t[i].c - t[i].a).normalized();
      QVERIFY((t[i].n - n).norm() < 1e-5f);
      QVERIFY(t[i].n.dot(t[i].a) > 0);  // outward on the sphere
    }
  }

  void plyRoundTrip() {
    const TriangleMesh m = sphereMesh();
    const auto file = test::scratchDir("export_ply") / "mesh.ply";
    writePlyMesh(file, m);
    const TriangleMesh back = readPlyMesh(file);
    QCOMPARE(back.vertices, m.vertices);
    QCOMPARE(back.faces, m.faces);
    QCOMPARE(back.vertex_normals, m.vertex_normals);
  }

  // An outside reader: Open3D (python3-open3d, installed by install-deps.sh --bench).
  void open3dReadsAllThree() {
    QProcess probe;
    probe.start("/usr/bin/python3", {"-c", "import open3d"});
    if (!probe.waitForFinished(60000) || probe.exitCode() != 0)
      QSKIP("python3-open3d is not installed");
    const TriangleMesh m = sphereMesh();
    const auto dir = test::scratchDir("export_open3d");
    writePlyMesh(dir / "mesh.ply", m);
    writeObjMesh(dir / "mesh.obj", m);
    writeStlMesh(dir / "mesh.stl", m);
    const char* script = R"(
import sys, open3d as o3d
for f in sys.argv[1:]:
    m = o3d.io.read_triangle_mesh(f)
    if f.endswith('.stl'):
        m.remove_duplicated_vertices()
    print(len(m.vertices), len(m.triangles), '%.6f' % m.get_surface_area(), int(m.is_edge_manifold()), int(m.is_watertight()))
)";
    QProcess py;
    py.start("/usr/bin/python3", {"-c", script, QString::fromStdString((dir / "mesh.ply").string()),
                                  QString::fromStdString((dir / "mesh.obj").string()),
                                  QString::fromStdString((dir / "mesh.stl").string())});
    QVERIFY(py.waitForFinished(120000));
    QCOMPARE(py.exitCode(), 0);
    const QStringList lines = QString::fromUtf8(py.readAllStandardOutput()).trimmed().split('\n');
    QCOMPARE(lines.size(), 3);
    for (const QString& line : lines) {
      const QStringList v = line.split(' ');
      QCOMPARE(v[0].toULongLong(), qulonglong(m.vertexCount()));
      QCOMPARE(v[1].toULongLong(), qulonglong(m.faceCount()));
      QVERIFY(std::abs(v[2].toDouble() - m.area()) < 1e-4 * m.area());
      QCOMPARE(v[3], QString("1"));
      QCOMPARE(v[4], QString("1"));
    }
  }
};

QTEST_APPLESS_MAIN(TestMeshExport)
#include "test_mesh_export.moc"
