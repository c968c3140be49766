// PLY reader/writer: the Stanford bunny scans and meshes (ASCII PLY, with obj_info and
// range_grid elements), any property order and type, both binary byte orders, round
// trips (also read back by PCL's PLY reader), bad input.
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/io/ply.hpp"
#include "io_test_util.hpp"

using namespace wl;
namespace fs = std::filesystem;

namespace {

template <class T>
void putLE(std::string& s, T v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
void putBE(std::string& s, T v) {
  char b[sizeof v];
  std::memcpy(b, &v, sizeof v);
  for (std::size_t k = 0; k < sizeof v; ++k) s += b[sizeof v - 1 - k];
}

// Independent parse of an ASCII PLY's first `n` vertex lines (x y z are the first three
// values on each line in the bunny files).
std::vector<Eigen::Vector3f> asciiVertices(const std::string& text, std::size_t n) {
  std::istringstream in(text.substr(text.find("end_header\n") + 11));
  std::vector<Eigen::Vector3f> v;
  std::string line;
  while (v.size() < n && std::getline(in, line)) {
    std::istringstream ls(line);
    float x, y, z;
    ls >> x >> y >> z;
    v.emplace_back(x, y, z);
  }
  return v;
}

}  // namespace

class TestPly : public QObject {
  Q_OBJECT

 private slots:
  void bunnyScans_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("documented");  // vertex counts stated in PROVENANCE.txt
    const std::pair<const char*, int> files[] = {{"bun000.ply", 40256}, {"bun045.ply", 40097},
                                                 {"bun090.ply", 30379}, {"bun180.ply", 40251},
                                                 {"bun270.ply", 31701}, {"bun315.ply", 35336},
                                                 {"chin.ply", 37738},   {"ear_back.ply", 32193},
                                                 {"top2.ply", 38298},   {"top3.ply", 36023}};
    for (const auto& [f, n] : files) QTest::newRow(f) << QString(f) << n;
  }

  void bunnyScans() {
    QFETCH(QString, name);
    QFETCH(int, documented);
    const std::string rel = "stanford_bunny/data/" + name.toStdString();
    WL_REQUIRE_DATA(rel);
    const fs::path file = test::dataDir() / rel;
    const std::string text = test::slurp(file);
    const auto header_n = test::headerNumber(text, "element vertex");
    QVERIFY(header_n.has_value());
    QCOMPARE(*header_n, static_cast<std::uint64_t>(documented));
    ReadStats stats;
    const PointCloud c = readPlyCloud(file, stats);
    QCOMPARE(static_cast<int>(c.size()), documented);
    QCOMPARE(stats.format, std::string("ply ascii"));
    const auto ref = asciiVertices(text, c.size());
    QCOMPARE(ref.size(), c.size());
    Bounds3f rb;
    for (std::size_t i = 0; i < c.size(); ++i) {
      QVERIFY2(c.points[i] == ref[i], qPrintable(QString("vertex %1 differs").arg(i)));
      rb.extend(ref[i]);
    }
    QVERIFY(c.bounds().min == rb.min && c.bounds().max == rb.max);
    // The bunny is ~0.15-0.2 m across (Stanford data in metres).
    QVERIFY(rb.size().maxCoeff() > 0.1f && rb.size().maxCoeff() < 0.3f);
  }

  void bunnyMeshes_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("vertices");
    QTest::addColumn<int>("faces");
    QTest::newRow("bun_zipper") << "bun_zipper.ply" << 35947 << 69451;
    QTest::newRow("res2") << "bun_zipper_res2.ply" << 8171 << 16301;
    QTest::newRow("res3") << "bun_zipper_res3.ply" << 1889 << 3851;
    QTest::newRow("res4") << "bun_zipper_res4.ply" << 453 << 948;
  }

  void bunnyMeshes() {
    QFETCH(QString, name);
    QFETCH(int, vertices);
    QFETCH(int, faces);
    const std::string rel = "stanford_bunny/reconstruction/" + name.toStdString();
    WL_REQUIRE_DATA(rel);
    const fs::path file = test::dataDir() / rel;
    const std::string text = test::slurp(file);
    QCOMPARE(test::headerNumber(text, "element vertex").value_or(0),
             static_cast<std::uint64_t>(vertices));
    QCOMPARE(test::headerNumber(text, "element face").value_or(0),
             static_cast<std::uint64_t>(faces));
    const TriangleMesh m = readPlyMesh(file);
    QCOMPARE(static_cast<int>(m.vertexCount()), vertices);
    QCOMPARE(static_cast<int>(m.faceCount()), faces);  // all triangles
    m.checkConsistent();
    // First face, parsed independently: the line after the last vertex line.
    std::istringstream in(text.substr(text.find("end_header\n") + 11));
    std::string line;
    for (int i = 0; i <= vertices; ++i) std::getline(in, line);
    std::istringstream fl(line);
    int k, a, b, c;
    fl >> k >> a >> b >> c;
    QCOMPARE(k, 3);
    QCOMPARE(m.faces[0], Eigen::Vector3i(a, b, c));
    // Closed-ish bunny surface of about 0.057 m^2 (full res); coarser meshes a bit less.
    QVERIFY(m.area() > 0.04 && m.area() < 0.07);
    const PointCloud cloud = readPlyCloud(file);  // the same file as a cloud: has intensity
    QCOMPARE(static_cast<int>(cloud.size()), vertices);
    QVERIFY(cloud.hasIntensity());
  }

  void cloudRoundTrip_data() {
    QTest::addColumn<bool>("ascii");
    QTest::newRow("binary_le") << false;
    QTest::newRow("ascii") << true;
  }

  void cloudRoundTrip() {
    QFETCH(bool, ascii);
    const auto dir = test::scratchDir("ply_roundtrip");
    std::mt19937 rng(5);
    std::normal_distribution<float> d(0, 10);
    PointCloud c;
    std::vector<float> prob;
    for (int i = 0; i < 4000; ++i) {
      c.points.emplace_back(d(rng), d(rng), d(rng));
      c.intensity.push_back(std::abs(d(rng)));
      c.normals.push_back(Eigen::Vector3f(d(rng), d(rng), d(rng)).normalized());
      c.source.push_back(static_cast<std::uint8_t>(i % 2));
      prob.push_back(static_cast<float>(i) / 4000.0f);
    }
    PlyCloudExtras extra;
    extra.float_props.emplace_back("probability", &prob);
    const fs::path f = dir / "c.ply";
    writePlyCloud(f, c, extra, ascii ? PlyEncoding::Ascii : PlyEncoding::BinaryLittleEndian);
    QCOMPARE(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
    const PointCloud r = readPlyCloud(f);
    QCOMPARE(r.size(), c.size());
    QVERIFY(r.points == c.points);
    QVERIFY(r.intensity == c.intensity);
    QVERIFY(r.normals == c.normals);
    QVERIFY(r.source == c.source);
    // PCL's PLY reader on our file.
    pcl::PointCloud<pcl::PointXYZINormal> ref;
    QCOMPARE(pcl::io::loadPLYFile(f.string(), ref), 0);
    QCOMPARE(static_cast<std::size_t>(ref.size()), c.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
      QVERIFY(ref[i].getVector3fMap() == c.points[i]);
      QCOMPARE(ref[i].intensity, c.intensity[i]);
    }
  }

  void meshRoundTrip() {
    const auto dir = test::scratchDir("ply_mesh");
    TriangleMesh m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    m.vertex_normals = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.face_submerged = {1, 0, 1, 0};
    for (auto enc : {PlyEncoding::BinaryLittleEndian, PlyEncoding::Ascii}) {
      writePlyMesh(dir / "m.ply", m, enc);
      const TriangleMesh r = readPlyMesh(dir / "m.ply");
      QVERIFY(r.vertices == m.vertices);
      QVERIFY(r.faces == m.faces);
      QVERIFY(r.vertex_normals == m.vertex_normals);
      QVERIFY(r.face_submerged == m.face_submerged);
    }
    TriangleMesh plain = m;
    plain.vertex_normals.clear();
    plain.face_submerged.clear();
    writePlyMesh(dir / "p.ply", plain);
    const TriangleMesh r = readPlyMesh(dir / "p.ply");
    QVERIFY(r.vertex_normals.empty() && r.face_submerged.empty());
    QCOMPARE(r.faces.size(), std::size_t{4});
  }

  // Any property order and type, both byte orders, list properties inside the vertex
  // element, quads fan-triangulated, `submerged` before the index list.
  void anyLayoutBothEndians() {
    const auto dir = test::scratchDir("ply_layout");
    for (bool big : {false, true}) {
      std::string s =
          std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
          " 1.0\ncomment odd layout\nelement vertex 4\nproperty uchar scalar_intensity\n"
          "property double z\nproperty list uchar short junk\nproperty short y\nproperty float x\n"
          "element face 1\nproperty uchar submerged\nproperty list uint int vertex_indices\n"
          "element extra 2\nproperty int value\nend_header\n";
      for (int i = 0; i < 4; ++i) {
        auto put8 = [&](std::uint8_t v) { s += static_cast<char>(v); };
        put8(static_cast<std::uint8_t>(10 * i));
        big ? putBE<double>(s, 0.5 * i) : putLE<double>(s, 0.5 * i);
        put8(2);
        for (int k = 0; k < 2; ++k) big ? putBE<std::int16_t>(s, 7) : putLE<std::int16_t>(s, 7);
        big ? putBE<std::int16_t>(s, static_cast<std::int16_t>(-i))
            : putLE<std::int16_t>(s, static_cast<std::int16_t>(-i));
        big ? putBE<float>(s, 1.25f * i) : putLE<float>(s, 1.25f * i);
      }
      s += static_cast<char>(1);
      big ? putBE<std::uint32_t>(s, 4) : putLE<std::uint32_t>(s, 4);
      for (int v : {0, 1, 2, 3}) big ? putBE<std::int32_t>(s, v) : putLE<std::int32_t>(s, v);
      for (int v : {5, 6}) big ? putBE<std::int32_t>(s, v) : putLE<std::int32_t>(s, v);
      const fs::path f = dir / (big ? "be.ply" : "le.ply");
      test::spit(f, s);
      ReadStats stats;
      const PointCloud c = readPlyCloud(f, stats);
      QCOMPARE(stats.format,
               std::string(big ? "ply binary_big_endian" : "ply binary_little_endian"));
      QCOMPARE(c.size(), std::size_t{4});
      for (int i = 0; i < 4; ++i) {
        QCOMPARE(c.points[static_cast<std::size_t>(i)], Eigen::Vector3f(1.25f * i, -i, 0.5f * i));
        QCOMPARE(c.intensity[static_cast<std::size_t>(i)], 10.0f * i);
      }
      const TriangleMesh m = readPlyMesh(f);
      QCOMPARE(m.faces.size(), std::size_t{2});  // the quad as a fan
      QCOMPARE(m.faces[0], Eigen::Vector3i(0, 1, 2));
      QCOMPARE(m.faces[1], Eigen::Vector3i(0, 2, 3));
      QVERIFY(m.face_submerged == std::vector<std::uint8_t>({1, 1}));
    }
  }

  void nonFiniteVertices() {
    const auto dir = test::scratchDir("ply_nan");
    const std::string hdr =
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
        "property float z\nend_header\n";
    test::spit(dir / "a.ply", hdr + "1 2 3\nnan 1 1\n1 -inf 1\n4 5 6\n");
    PointCloud c;
    c.points = {{1, 2, 3}, {std::numeric_limits<float>::quiet_NaN(), 0, 0}, {4, 5, 6}};
    c.intensity = {1, 2, 3};
    writePlyCloud(dir / "b.ply", c);
    ReadStats sa, sb;
    const PointCloud a = readPlyCloud(dir / "a.ply", sa);
    const PointCloud b = readPlyCloud(dir / "b.ply", sb);
    QCOMPARE(a.size(), std::size_t{2});
    QCOMPARE(sa.dropped_non_finite, std::uint64_t{2});
    QCOMPARE(b.size(), std::size_t{2});
    QCOMPARE(sb.dropped_non_finite, std::uint64_t{1});
    QCOMPARE(b.intensity[1], 3.0f);  // channels stay aligned with their points
    test::expectInputError([&] { readPlyMesh(dir / "a.ply"); }, dir / "a.ply", std::nullopt,
                           "non-finite");
  }

  void badInput() {
    const auto dir = test::scratchDir("ply_bad");
    PointCloud c;
    for (int i = 0; i < 100; ++i) c.points.emplace_back(i, i, i);
    writePlyCloud(dir / "good.ply", c);
    const std::string good = test::slurp(dir / "good.ply");
    const std::size_t data_at = good.find("end_header\n") + 11;

    const fs::path trunc = dir / "trunc.ply";
    test::spit(trunc, good.substr(0, data_at + 40 * 12 + 5));
    const std::string tmsg =
        test::expectInputError([&] { readPlyCloud(trunc); }, trunc, std::nullopt, "truncated");
    QVERIFY(tmsg.find("record 40") != std::string::npos);

    const fs::path atrunc = dir / "atrunc.ply";
    test::spit(atrunc,
               "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float "
               "y\nproperty float z\n"
               "end_header\n1 2 3\n4 5 6\n");
    test::expectInputError([&] { readPlyCloud(atrunc); }, atrunc, std::nullopt, "vertex 3");

    const fs::path empty = dir / "empty.ply";
    test::spit(empty, "");
    test::expectInputError([&] { readPlyCloud(empty); }, empty, 0, "empty");

    const fs::path magic = dir / "magic.ply";
    test::spit(magic, "# .PCD v0.7\nVERSION 0.7\n");
    test::expectInputError([&] { readPlyCloud(magic); }, magic, 0, "magic");

    const fs::path noend = dir / "noend.ply";
    test::spit(noend, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n");
    test::expectInputError([&] { readPlyCloud(noend); }, noend, std::nullopt, "end_header");

    const fs::path type = dir / "type.ply";
    test::spit(type,
               "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n1\n");
    test::expectInputError([&] { readPlyCloud(type); }, type, 38, "unknown property type");

    const fs::path noz = dir / "noz.ply";
    test::spit(noz,
               "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float "
               "y\nend_header\n1 2\n");
    test::expectInputError([&] { readPlyCloud(noz); }, noz, std::nullopt, "x, y or z");

    const fs::path badnum = dir / "badnum.ply";
    const std::string h3 =
        "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
        "property float z\nend_header\n";
    test::spit(badnum, h3 + "1 2 3\n4 five 6\n");
    test::expectInputError([&] { readPlyCloud(badnum); }, badnum, h3.size() + 8,
                           "expected a number");

    const fs::path index = dir / "index.ply";
    test::spit(index,
               "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float "
               "y\nproperty float z\n"
               "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 "
               "0\n0 1 0\n3 0 1 7\n");
    test::expectInputError([&] { readPlyMesh(index); }, index, std::nullopt, "out of range");

    const fs::path list = dir / "list.ply";  // absurd list length in a binary face
    std::string l =
        "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\nproperty float "
        "y\n"
        "property float z\nelement face 1\nproperty list int int vertex_indices\nend_header\n";
    putLE<std::int32_t>(l, 2000000000);
    test::spit(list, l);
    test::expectInputError([&] { readPlyMesh(list); }, list, std::nullopt, "invalid length");
  }

  void fuzzNeverCrashes() {
    const auto dir = test::scratchDir("ply_fuzz");
    TriangleMesh m;
    for (int i = 0; i < 50; ++i) m.vertices.emplace_back(i, 2 * i, 3 * i);
    for (int i = 0; i + 2 < 50; ++i) m.faces.emplace_back(i, i + 1, i + 2);
    std::mt19937 rng(2);
    for (auto enc : {PlyEncoding::BinaryLittleEndian, PlyEncoding::Ascii}) {
      writePlyMesh(dir / "g.ply", m, enc);
      const std::string g = test::slurp(dir / "g.ply");
      for (int k = 0; k < 300; ++k) {
        std::string b = g;
        for (int j = 0; j < 1 + static_cast<int>(rng() % 8); ++j)
          b[rng() % b.size()] = static_cast<char>(rng());
        if (k % 3 == 0) b.resize(rng() % b.size());
        test::spit(dir / "f.ply", b);
        try {
          (void)readPlyMesh(dir / "f.ply");
        } catch (const InputError&) {
        }
        try {
          (void)readPlyCloud(dir / "f.ply");
        } catch (const InputError&) {
        }
      }
    }
  }
};

QTEST_APPLESS_MAIN(TestPly)
#include "test_ply.moc"
