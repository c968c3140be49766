// Per mesh vertex, the source of the nearest point (core/surface/vertex_sources.hpp)
// against brute force: random vertices and points with random sources, fed in chunks
// through a PLY cloud read back by PlyVertexStream (as the mesh stage reads dense.ply).
// The search radius is small on purpose, so most vertices need the later passes.
#include <QtTest/QtTest>
#include <filesystem>
#include <limits>
#include <random>

#include "core/io/ply.hpp"
#include "core/io/ply_vertex_stream.hpp"
#include "core/surface/vertex_sources.hpp"

using namespace wl;

class TestVertexSources : public QObject {
  Q_OBJECT
 private slots:
  void nearestSourceMatchesBruteForce() {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 4.0f);
    PointCloud cloud;
    for (int i = 0; i < 20000; ++i) {
      cloud.points.emplace_back(u(rng), u(rng), u(rng));
      cloud.source.push_back(static_cast<std::uint8_t>(rng() % 2));
    }
    std::vector<Eigen::Vector3f> vertices;
    for (int i = 0; i < 2000; ++i) vertices.emplace_back(u(rng), u(rng), u(rng) + 1.0f);
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / "wl_vertex_sources.ply";
    writePlyCloud(file, cloud);
    std::size_t chunks = 0;
    const CloudPass pass = [&](const std::function<void(const PointCloud&)>& feed) {
      PlyVertexStream stream(file);
      QVERIFY(stream.hasSource());
      QCOMPARE(stream.size(), std::uint64_t(cloud.size()));
      PointCloud chunk;
      while (stream.next(chunk, 3000)) {
        feed(chunk);
        ++chunks;
      }
    };
    VertexSourceStats st;
    const std::vector<std::uint8_t> got = nearestPointSources(vertices, pass, 0.02, st, 8);
    QCOMPARE(got.size(), vertices.size());
    QVERIFY(st.passes > 1);  // 0.02 m finds few points: the later passes do the work
    QCOMPARE(st.unresolved, std::size_t(0));
    QCOMPARE(chunks, st.passes * 7);  // 20000 points in chunks of 3000
    std::size_t sonar = 0;
    for (std::size_t v = 0; v < vertices.size(); ++v) {
      float best = std::numeric_limits<float>::infinity();
      std::uint8_t expected = 0;
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        const float d2 = (vertices[v] - cloud.points[i]).squaredNorm();
        if (d2 < best) best = d2, expected = cloud.source[i];
      }
      QCOMPARE(int(got[v]), int(expected));
      sonar += expected;
    }
    QCOMPARE(st.sonar_vertices, sonar);
    QVERIFY(sonar > 500 && sonar < 1500);  // both sources occur
  }

  // Too few passes: the vertices without a point within the last radius are counted.
  void unresolvedVerticesAreCounted() {
    PointCloud cloud;
    cloud.points = {Eigen::Vector3f(0, 0, 0)};
    cloud.source = {1};
    const std::vector<Eigen::Vector3f> vertices = {{0.01f, 0, 0}, {5, 0, 0}};
    VertexSourceStats st;
    const auto got = nearestPointSources(
        vertices, [&](const auto& feed) { feed(cloud); }, 0.1, st, 2);
    QCOMPARE(int(got[0]), 1);
    QCOMPARE(st.unresolved, std::size_t(1));
    QCOMPARE(st.final_radius_m, 0.2);
  }
};

QTEST_APPLESS_MAIN(TestVertexSources)
#include "test_vertex_sources.moc"
