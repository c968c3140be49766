// Mesh clean-up on crafted meshes whose defects are known by construction.
#include <Eigen/Geometry>
#include <QtTest/QtTest>

#include "core/surface/mesh_cleanup.hpp"

using namespace wl;

namespace {

// Unit square as two triangles (0 1 2) (0 2 3), counter-clockwise seen from +z.
TriangleMesh square() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.faces = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// Closed tetrahedron, outward orientation.
TriangleMesh tetrahedron(const Eigen::Vector3f& offset = Eigen::Vector3f::Zero()) {
  TriangleMesh m;
  m.vertices = {Eigen::Vector3f(0, 0, 0) + offset, Eigen::Vector3f(1, 0, 0) + offset,
                Eigen::Vector3f(0, 1, 0) + offset, Eigen::Vector3f(0, 0, 1) + offset};
  m.faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  return m;
}

void append(TriangleMesh& a, const TriangleMesh& b) {
  const int off = int(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto f : b.faces) a.faces.push_back(f + Eigen::Vector3i::Constant(off));
}

}  // namespace

class TestMeshCleanup : public QObject {
  Q_OBJECT
 private slots:
  void mergesDuplicateVertices() {
    TriangleMesh m = square();
    m.vertices.push_back(m.vertices[2]);  // 4 == 2
    m.faces[1] = {0, 4, 3};
    const CleanupResult r = cleanMesh(m);
    QCOMPARE(r.merged_vertices, std::size_t(1));
    QCOMPARE(m.vertexCount(), std::size_t(4));
    QCOMPARE(meshTopology(m).boundary_edges, std::size_t(4));  // now one connected square
  }

  void mergesWithinTolerance() {
    TriangleMesh m = square();
    m.vertices.push_back(m.vertices[2] + Eigen::Vector3f(1e-4f, 0, 0));
    m.faces[1] = {0, 4, 3};
    CleanupParams p;
    p.merge_distance_m = 1e-3;
    QCOMPARE(cleanMesh(m, p).merged_vertices, std::size_t(1));
    QCOMPARE(m.vertexCount(), std::size_t(4));
  }

  void removesDegenerateAndDuplicateFaces() {
    TriangleMesh m = square();
    m.vertices.push_back({2, 0, 0});  // 4: collinear with 0 and 1
    m.faces.push_back({0, 1, 1});     // repeated index
    m.faces.push_back({0, 1, 4});     // zero area
    m.faces.push_back({0, 2, 1});     // duplicate of face 0, flipped
    m.faces.push_back({1, 2, 0});     // duplicate of face 0, rotated
    const CleanupResult r = cleanMesh(m);
    QCOMPARE(r.degenerate_faces, std::size_t(2));
    QCOMPARE(r.duplicate_faces, std::size_t(2));
    QCOMPARE(m.faceCount(), std::size_t(2));
    QCOMPARE(r.unreferenced_vertices, std::size_t(1));
  }

  void fixesNonManifoldEdge() {
    // Three triangles on edge (0, 1): a fin.
    TriangleMesh m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0}, {0.5f, -1, 0}, {0.5f, 0, 1}};
    m.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
    QCOMPARE(meshTopology(m).non_manifold_edges, std::size_t(1));
    const CleanupResult r = cleanMesh(m);
    QCOMPARE(r.non_manifold_faces, std::size_t(1));
    const MeshTopology t = meshTopology(m);
    QCOMPARE(t.non_manifold_edges, std::size_t(0));
    QCOMPARE(m.faceCount(), std::size_t(2));
  }

  void orientsConsistentlyAndOutward() {
    TriangleMesh m = tetrahedron();
    std::swap(m.faces[1][1], m.faces[1][2]);  // one face flipped
    QCOMPARE(meshTopology(m).inconsistent_edges, std::size_t(3));
    CleanupResult r = cleanMesh(m);
    QCOMPARE(meshTopology(m).inconsistent_edges, std::size_t(0));
    QCOMPARE(r.flipped_faces, std::size_t(1));
    // All flipped (inward): the volume rule turns it outward again.
    TriangleMesh inward = tetrahedron();
    for (auto& f : inward.faces) std::swap(f[1], f[2]);
    r = cleanMesh(inward);
    QCOMPARE(r.flipped_faces, std::size_t(4));
    QCOMPARE(inward.faces, tetrahedron().faces);
    // With vertex normals, the normals decide: an open square facing -z is flipped.
    TriangleMesh sq = square();
    sq.vertex_normals.assign(4, Eigen::Vector3f(0, 0, -1));
    r = cleanMesh(sq);
    QCOMPARE(r.flipped_faces, std::size_t(2));
    const Eigen::Vector3f n = (sq.vertices[sq.faces[0][1]] - sq.vertices[sq.faces[0][0]])
                                  .cross(sq.vertices[sq.faces[0][2]] - sq.vertices[sq.faces[0][0]]);
    QVERIFY(n.z() < 0);
  }

  void removesSmallComponents() {
    TriangleMesh m = tetrahedron();
    TriangleMesh small = square();
    for (auto& v : small.vertices) v = v * 0.01f + Eigen::Vector3f(5, 5, 5);
    append(m, small);
    CleanupParams p;
    p.min_component_faces = 3;
    CleanupResult r = cleanMesh(m, p);
    QCOMPARE(r.removed_components, std::size_t(1));
    QCOMPARE(r.removed_component_faces, std::size_t(2));
    QCOMPARE(r.components, std::size_t(1));
    QCOMPARE(m.vertexCount(), std::size_t(4));
    // By area: the tetrahedron (area 2.37) stays, a 1e-4 m^2 square goes.
    append(m, small);
    p.min_component_faces = 0;
    p.min_component_area_m2 = 1e-3;
    r = cleanMesh(m, p);
    QCOMPARE(r.removed_components, std::size_t(1));
    QCOMPARE(m.faceCount(), std::size_t(4));
  }

  void splitsBowtieVertex() {
    // Two triangles touching only at vertex 0.
    TriangleMesh m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
    m.vertex_normals.assign(5, Eigen::Vector3f(0, 0, 1));
    m.faces = {{0, 1, 2}, {0, 3, 4}};
    QCOMPARE(meshTopology(m).non_manifold_vertices, std::size_t(1));
    const CleanupResult r = cleanMesh(m);
    QCOMPARE(r.split_vertices, std::size_t(1));
    QCOMPARE(m.vertexCount(), std::size_t(6));
    QCOMPARE(m.vertex_normals.size(), std::size_t(6));
    QCOMPARE(meshTopology(m).non_manifold_vertices, std::size_t(0));
    QVERIFY(m.faces[0][0] != m.faces[1][0]);
  }

  void keepsSubmergedFlagsAligned() {
    TriangleMesh m = square();
    m.face_submerged = {1, 0};
    m.faces.insert(m.faces.begin(), Eigen::Vector3i(0, 0, 1));  // degenerate first
    m.face_submerged.insert(m.face_submerged.begin(), 7);
    cleanMesh(m);
    QCOMPARE(m.faceCount(), std::size_t(2));
    QCOMPARE(m.face_submerged, (std::vector<std::uint8_t>{1, 0}));
  }

  void vertexNormalsFromFaces() {
    TriangleMesh m = square();
    computeVertexNormals(m);
    for (const auto& n : m.vertex_normals) QVERIFY((n - Eigen::Vector3f(0, 0, 1)).norm() < 1e-6f);
  }

  // Holes as the report counts them: one per connected chain of boundary edges.
  void countsBoundaryLoops() {
    QCOMPARE(meshTopology(tetrahedron()).boundary_loops, std::size_t(0));
    QCOMPARE(meshTopology(square()).boundary_loops, std::size_t(1));
    TriangleMesh two = square();
    TriangleMesh other = square();
    for (auto& v : other.vertices) v.x() += 3;
    append(two, other);
    append(two, tetrahedron(Eigen::Vector3f(0, 5, 0)));
    const MeshTopology t = meshTopology(two);
    QCOMPARE(t.boundary_loops, std::size_t(2));
    QCOMPARE(t.boundary_edges, std::size_t(8));
    TriangleMesh open_tet = tetrahedron();
    open_tet.faces.pop_back();  // one face missing: a triangular hole
    QCOMPARE(meshTopology(open_tet).boundary_loops, std::size_t(1));
  }
};

QTEST_APPLESS_MAIN(TestMeshCleanup)
#include "test_mesh_cleanup.moc"
