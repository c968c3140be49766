// Screened Poisson through PCL on surfaces with known geometry, and its trimming.
#include <QtTest/QtTest>
#include <limits>
#include <numbers>

#include "core/common/error.hpp"
#include "core/surface/mesh_cleanup.hpp"
#include "core/surface/mesh_distance.hpp"
#include "core/surface/mesher.hpp"
#include "core/surface/poisson.hpp"
#include "surface_samples.hpp"

using namespace wl;

class TestPoisson : public QObject {
  Q_OBJECT
 private slots:
  void sphereRadius() {
    const PointCloud c = test::fibonacciSphere(20000, 1.0, {3, -2, 1});
    PoissonParams p;
    p.depth = 7;
    p.density_trim_quantile = 0;  // as PoissonParams{} had it before the table's 0.05
    const PoissonResult r = poissonReconstruct(c, p, Progress::null());
    QVERIFY(r.mesh.faceCount() > 1000);
    QCOMPARE(r.trimmed_vertices, std::size_t(0));  // a closed sample set: nothing to trim
    double mean = 0, worst = 0;
    for (const auto& v : r.mesh.vertices) {
      const double d = (v.cast<double>() - Eigen::Vector3d(3, -2, 1)).norm();
      mean += d;
      worst = std::max(worst, std::abs(d - 1));
    }
    mean /= double(r.mesh.vertexCount());
    // Leaf cell 2.2 / 2^7 = 0.017 m: the iso-surface stays within a leaf of the sphere
    // and its mean radius within a quarter leaf.
    QVERIFY2(std::abs(mean - 1) < 0.25 * r.leaf_size_m, qPrintable(QString::number(mean, 'g', 8)));
    QVERIFY2(worst < r.leaf_size_m, qPrintable(QString::number(worst)));
    const MeshTopology t = meshTopology(r.mesh);
    QCOMPARE(t.boundary_edges, std::size_t(0));
    QCOMPARE(t.non_manifold_edges, std::size_t(0));
    QCOMPARE(t.inconsistent_edges, std::size_t(0));
    QVERIFY(std::abs(r.mesh.area() / (4 * std::numbers::pi) - 1) < 0.01);
    // Outward: the vertex normals (from the faces) point away from the centre.
    std::size_t outward = 0;
    for (std::size_t i = 0; i < r.mesh.vertexCount(); ++i)
      outward += r.mesh.vertex_normals[i].dot(r.mesh.vertices[i] - Eigen::Vector3f(3, -2, 1)) > 0;
    QCOMPARE(outward, r.mesh.vertexCount());
  }

  // A hemisphere: Poisson closes it with a made-up cap; distance trimming removes it.
  void trimsSurfaceAwayFromSamples() {
    PointCloud full = test::fibonacciSphere(20000, 1.0);
    PointCloud half;
    for (std::size_t i = 0; i < full.size(); ++i)
      if (full.points[i].z() > 0) {
        half.points.push_back(full.points[i]);
        half.normals.push_back(full.normals[i]);
      }
    PoissonParams p;
    p.depth = 7;
    p.trim_distance_m = std::numeric_limits<double>::infinity();  // no distance trimming
    p.density_trim_quantile = 0;  // nor by density (PoissonParams{} before the table's 0.05)
    const PoissonResult untrimmed = poissonReconstruct(half, p, Progress::null());
    p.trim_distance_m = 0.05;
    const PoissonResult trimmed = poissonReconstruct(half, p, Progress::null());
    QVERIFY(trimmed.trimmed_vertices > 0);
    QVERIFY(untrimmed.mesh.area() > 1.3 * trimmed.mesh.area());
    // What is left is the hemisphere: area 2 pi within 5 %, every vertex near a sample.
    QVERIFY2(std::abs(trimmed.mesh.area() / (2 * std::numbers::pi) - 1) < 0.05,
             qPrintable(QString::number(trimmed.mesh.area())));
    const MeshDistance to_mesh(trimmed.mesh);
    QVERIFY(shareWithin(half.points, trimmed.mesh, 0.02) > 0.99);
    for (const auto& v : trimmed.mesh.vertices) QVERIFY(v.z() > -0.06f);
  }

  void densityQuantile() {
    TriangleMesh m;
    PointCloud samples;
    // Vertices 0..9 along x; samples crowd around x = 0..4 only.
    for (int i = 0; i < 10; ++i) m.vertices.emplace_back(float(i), 0.f, 0.f);
    for (int i = 0; i + 2 < 10; ++i) m.faces.emplace_back(i, i + 1, i + 2);
    for (int i = 0; i < 5; ++i)
      for (int k = 0; k < 20; ++k)
        samples.points.emplace_back(float(i) + 0.01f * float(k), 0.f, 0.f);
    for (int i = 5; i < 10; ++i) samples.points.emplace_back(float(i), 0.f, 0.f);
    const std::size_t removed = trimBySamples(m, samples, 0, 0.3, 0.5);
    QCOMPARE(removed, std::size_t(5));  // the sparse half
    for (const auto& v : m.vertices) QVERIFY(v.x() < 4.5f);
  }

  void meshCloudEstimatesNormals() {
    PointCloud c = test::fibonacciSphere(20000, 1.0);
    c.normals.clear();
    MeshParams mp;
    mp.mesher = Mesher::Poisson;
    mp.poisson.depth = 7;
    mp.poisson.density_trim_quantile = 0;  // as MeshParams{} had it before the table's 0.05
    const MeshResult r = meshCloud(c, mp, Progress::null());
    QVERIFY(r.normals_estimated);
    QVERIFY(r.mesh.faceCount() > 1000);
    double vol = 0;
    for (const auto& f : r.mesh.faces)
      vol += r.mesh.vertices[f[0]].cast<double>().dot(
          r.mesh.vertices[f[1]].cast<double>().cross(r.mesh.vertices[f[2]].cast<double>()));
    QVERIFY(std::abs(vol / 6 / (4.0 / 3 * std::numbers::pi) - 1) < 0.03);
  }

  void rejectsBadInput() {
    PointCloud c = test::fibonacciSphere(100, 1.0);
    PoissonParams p;
    p.depth = 0;
    QVERIFY_THROWS_EXCEPTION(UsageError, poissonReconstruct(c, p, Progress::null()));
    c.normals.clear();
    p.depth = 6;
    QVERIFY_THROWS_EXCEPTION(UsageError, poissonReconstruct(c, p, Progress::null()));
  }
};

QTEST_APPLESS_MAIN(TestPoisson)
#include "test_poisson.moc"
