// Ball pivoting on surfaces with known area and topology, and on the Stanford bunny.
#include <QtTest/QtTest>
#include <algorithm>
#include <numbers>
#include <numeric>
#include <random>

#include "core/common/error.hpp"
#include "core/io/ply.hpp"
#include "core/surface/ball_pivoting.hpp"
#include "core/surface/mesh_cleanup.hpp"
#include "core/surface/mesh_distance.hpp"
#include "core/surface/mesher.hpp"
#include "surface_samples.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;

namespace {

TriangleMesh bpaClean(const PointCloud& c, std::vector<double> radii,
                      BallPivotingResult* out = nullptr, int block_cells = 0,
                      bool parallel = true) {
  BallPivotingParams p;
  p.radii_m = std::move(radii);
  p.block_cells = block_cells;
  p.parallel = parallel;
  BallPivotingResult r = ballPivoting(c, p, Progress::null());
  TriangleMesh m = r.mesh;
  cleanMesh(m);
  if (out) *out = std::move(r);
  return m;
}

double signedVolume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& f : m.faces)
    v += m.vertices[f[0]].cast<double>().dot(
        m.vertices[f[1]].cast<double>().cross(m.vertices[f[2]].cast<double>()));
  return v / 6.0;
}

std::vector<std::array<int, 3>> canonicalFaces(const TriangleMesh& m) {
  std::vector<std::array<int, 3>> out;
  for (const auto& f : m.faces) {
    int k = 0;
    for (int i = 1; i < 3; ++i)
      if (f[i] < f[k]) k = i;
    out.push_back({f[k], f[(k + 1) % 3], f[(k + 2) % 3]});  // rotation keeps orientation
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

class TestBallPivoting : public QObject {
  Q_OBJECT
 private slots:
  void closedSphereFromLattice() {
    const std::size_t n = 20000;
    const PointCloud c = test::fibonacciSphere(n, 1.0);
    const double spacing = std::sqrt(4 * std::numbers::pi / double(n));
    BallPivotingResult r;
    const TriangleMesh m = bpaClean(c, {spacing}, &r);
    const MeshTopology t = meshTopology(m);
    QCOMPARE(t.non_manifold_edges, std::size_t(0));
    QCOMPARE(t.inconsistent_edges, std::size_t(0));
    QCOMPARE(t.boundary_edges, std::size_t(0));  // closed
    QCOMPARE(t.components, std::size_t(1));
    QCOMPARE(m.vertexCount(), n);  // every point used
    QVERIFY(signedVolume(m) > 0);  // oriented outward
    // Inscribed polyhedron: area deficit ~ (edge / R)^2 / 6 ~ 1e-4; 0.5 % is generous.
    QVERIFY2(std::abs(m.area() / (4 * std::numbers::pi) - 1) < 5e-3,
             qPrintable(QString::number(m.area())));
    QCOMPARE(shareWithin(c.points, m, spacing), 1.0);
  }

  void randomSphereSeveralRadii() {
    const std::size_t n = 30000;
    const PointCloud c = test::randomSphere(n, 2.0);
    const double spacing = std::sqrt(4 * std::numbers::pi * 4.0 / double(n));
    const std::vector<double> radii{spacing, 2 * spacing, 3 * spacing};
    BallPivotingResult r;
    const TriangleMesh m = bpaClean(c, radii, &r);
    QCOMPARE(r.faces_per_radius.size(), std::size_t(3));
    QVERIFY(r.faces_per_radius[1] > 0);  // the larger balls fill what the small one left
    const MeshTopology t = meshTopology(m);
    QCOMPARE(t.non_manifold_edges, std::size_t(0));
    QCOMPARE(t.inconsistent_edges, std::size_t(0));
    // Random sampling leaves a few gaps wider than 3 spacings: 1 % of the area at most.
    const double area = 4 * std::numbers::pi * 4.0;
    QVERIFY2(m.area() > 0.99 * area && m.area() < 1.001 * area,
             qPrintable(QString::number(m.area() / area)));
    QVERIFY(signedVolume(m) > 0);
    QVERIFY(shareWithin(c.points, m, radii.back()) > 0.999);
  }

  void planeIsOneDisk() {
    const PointCloud c = test::jitteredPlane(1.0, 0.02, 0.004);
    const TriangleMesh m = bpaClean(c, {0.02});
    const MeshTopology t = meshTopology(m);
    QCOMPARE(t.non_manifold_edges, std::size_t(0));
    QCOMPARE(t.inconsistent_edges, std::size_t(0));
    QCOMPARE(t.components, std::size_t(1));
    // A disk: Euler characteristic V - E + F = 1 (no holes), outline of 4 x 50 edges.
    QCOMPARE(long(m.vertexCount()) - long(t.edges) + long(m.faceCount()), 1L);
    QCOMPARE(t.boundary_edges, std::size_t(200));
    QVERIFY2(std::abs(m.area() - 1.0) < 1e-3, qPrintable(QString::number(m.area())));
    for (const auto& f : m.faces) {  // every triangle faces +z like the normals
      const Eigen::Vector3f nrm =
          (m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]);
      QVERIFY(nrm.z() > 0);
    }
  }

  void closedBox() {
    const Eigen::Vector3d size(1.0, 0.6, 0.4);
    const PointCloud c = test::boxSurface(size, 0.02);
    const TriangleMesh m = bpaClean(c, {0.02});
    const MeshTopology t = meshTopology(m);
    QCOMPARE(t.non_manifold_edges, std::size_t(0));
    QCOMPARE(t.inconsistent_edges, std::size_t(0));
    QCOMPARE(t.boundary_edges, std::size_t(0));
    QCOMPARE(m.vertexCount(), c.size());
    const double area = 2 * (size.x() * size.y() + size.y() * size.z() + size.z() * size.x());
    QVERIFY2(std::abs(m.area() / area - 1) < 1e-3, qPrintable(QString::number(m.area() / area)));
    QVERIFY2(std::abs(signedVolume(m) / size.prod() - 1) < 1e-3,
             qPrintable(QString::number(signedVolume(m))));
  }

  // The block partition changes nothing but the schedule: parallel and serial runs, and
  // small blocks (many seams), give the same closed surface.
  void parallelEqualsSerialAndSeamsClose() {
    const PointCloud c = test::fibonacciSphere(20000, 1.0);
    const double spacing = std::sqrt(4 * std::numbers::pi / 20000.0);
    BallPivotingResult par, ser, small;
    bpaClean(c, {spacing, 2 * spacing}, &par, 8, true);
    bpaClean(c, {spacing, 2 * spacing}, &ser, 8, false);
    QVERIFY(par.blocks > 8);
    QVERIFY(par.seam_faces > 0);
    QCOMPARE(canonicalFaces(par.mesh), canonicalFaces(ser.mesh));
    const TriangleMesh m = bpaClean(c, {spacing}, &small, 8, true);
    QCOMPARE(meshTopology(m).boundary_edges, std::size_t(0));
    QCOMPARE(m.vertexCount(), c.size());
  }

  // ballPivoting renumbers the points in grid order internally and maps the faces back:
  // the input order must not matter. A shuffled lattice (no co-circular ties) gives the
  // same triangles on the same input points, and the vertices stay in input order.
  void inputOrderDoesNotMatter() {
    const std::size_t n = 20000;
    const PointCloud c = test::fibonacciSphere(n, 1.0);
    const double spacing = std::sqrt(4 * std::numbers::pi / double(n));
    std::vector<int> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), std::mt19937(11));
    PointCloud shuffled;
    for (int i : perm) {
      shuffled.points.push_back(c.points[std::size_t(i)]);
      shuffled.normals.push_back(c.normals[std::size_t(i)]);
    }
    BallPivotingParams p;
    p.radii_m = {spacing, 2 * spacing};
    const BallPivotingResult ra = ballPivoting(c, p, Progress::null());
    const BallPivotingResult rb = ballPivoting(shuffled, p, Progress::null());
    QCOMPARE(rb.mesh.vertices, shuffled.points);
    TriangleMesh mapped;
    for (const auto& f : rb.mesh.faces)
      mapped.faces.emplace_back(perm[std::size_t(f[0])], perm[std::size_t(f[1])],
                                perm[std::size_t(f[2])]);
    QCOMPARE(ra.mesh.faceCount(), 2 * n - 4);  // closed genus-0 surface on all points
    QCOMPARE(canonicalFaces(mapped), canonicalFaces(ra.mesh));
  }

  void rejectsBadInput() {
    PointCloud c = test::fibonacciSphere(100, 1.0);
    BallPivotingParams p;
    QVERIFY_THROWS_EXCEPTION(UsageError, ballPivoting(c, p, Progress::null()));  // no radius
    p.radii_m = {-1};
    QVERIFY_THROWS_EXCEPTION(UsageError, ballPivoting(c, p, Progress::null()));
    p.radii_m = {0.3};
    c.normals.clear();
    QVERIFY_THROWS_EXCEPTION(UsageError, ballPivoting(c, p, Progress::null()));
  }

  void cancels() {
    const PointCloud c = test::fibonacciSphere(50000, 1.0);
    Progress progress;
    progress.cancel();
    BallPivotingParams p;
    p.radii_m = {0.02};
    QVERIFY_THROWS_EXCEPTION(CancelledError, ballPivoting(c, p, progress));
  }

  // Real data: the vertices of Stanford's bunny reconstruction, meshed again and compared
  // with the original mesh.
  void stanfordBunny() {
    WL_REQUIRE_DATA("stanford_bunny/reconstruction/bun_zipper.ply");
    TriangleMesh truth =
        readPlyMesh(test::dataDir() / "stanford_bunny/reconstruction/bun_zipper.ply");
    computeVertexNormals(truth);  // orientation reference for the points (the file has none)
    PointCloud c;
    c.points = truth.vertices;
    c.normals = truth.vertex_normals;
    const double r = estimateBallRadius(c, 1.0);  // mean spacing
    MeshParams mp;
    mp.mesher = Mesher::BallPivoting;  // MeshParams{} is the table's Poisson
    mp.radii_m = {r, 2 * r, 4 * r};
    const MeshResult res = meshCloud(c, mp, Progress::null());
    const TriangleMesh& m = res.mesh;
    const MeshTopology t = meshTopology(m);
    QCOMPARE(t.non_manifold_edges, std::size_t(0));
    QCOMPARE(t.inconsistent_edges, std::size_t(0));
    // Completeness: the original vertices within one radius of the new mesh.
    const double completeness = shareWithin(truth.vertices, m, mp.radii_m.front());
    // Accuracy: face centroids of the new mesh against the original surface.
    std::vector<Eigen::Vector3f> centroids;
    for (const auto& f : m.faces)
      centroids.push_back((m.vertices[f[0]] + m.vertices[f[1]] + m.vertices[f[2]]) / 3.f);
    auto d = MeshDistance(truth).distances(centroids);
    std::sort(d.begin(), d.end());
    const double p95 = d[d.size() * 95 / 100];
    const double area_ratio = m.area() / truth.area();
    const MeshTopology tt = meshTopology(truth);
    qInfo("bunny: original %zu boundary edges, ours %zu in %zu components", tt.boundary_edges,
          t.boundary_edges, t.components);
    qInfo(
        "bunny: spacing %.5f m, %zu faces, completeness %.4f, accuracy p95 %.6f m, area ratio "
        "%.4f, %.2f s",
        r, m.faceCount(), completeness, p95, area_ratio, res.wall_s);
    QVERIFY(completeness >
            0.995);           // the scan's own holes (base) are not filled by balls of 4 spacings
    QVERIFY(p95 < 0.25 * r);  // the same points: triangles stay within a quarter spacing
    // Balls of up to 4 spacings cannot enter the scan's small concave dips (a sample sits
    // inside every ball touching the dip's rim: measured 0.2-0.9 mm above the rim plane),
    // so BPA leaves ~300 small holes there, about 2 % of the area.
    QVERIFY(area_ratio > 0.97 && area_ratio < 1.005);
  }
};

QTEST_APPLESS_MAIN(TestBallPivoting)
#include "test_ball_pivoting.moc"
