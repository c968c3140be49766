#pragma once
// Mesh clean-up after reconstruction: merge duplicate vertices, drop degenerate and
// duplicate faces, make every edge manifold (at most two faces), orient each connected
// component consistently (and outward: along the vertex normals, else positive volume),
// drop tiny components, split vertices where several fans meet at one point, and drop
// unreferenced vertices. Channels (vertex_normals, face_submerged) follow the edits.
#include <cstddef>
#include <nlohmann/json.hpp>

#include "core/geometry/mesh.hpp"

namespace wl {

struct CleanupParams {
  double merge_distance_m = 0.0;        // merge vertices closer than this; 0: identical
                                        // only; negative: no merging
  std::size_t min_component_faces = 0;  // drop components with fewer faces
  double min_component_area_m2 = 0.0;   // ... or with a smaller area
  bool fix_non_manifold_edges = true;   // keep the first two faces of an edge, drop the rest
  bool orient = true;                   // consistent orientation per component
  bool split_non_manifold_vertices = true;
  bool remove_unreferenced_vertices = true;
};

struct CleanupResult {
  std::size_t merged_vertices = 0;
  std::size_t degenerate_faces = 0;
  std::size_t duplicate_faces = 0;
  std::size_t non_manifold_faces = 0;  // removed to make edges manifold
  std::size_t flipped_faces = 0;
  std::size_t non_orientable_components = 0;
  std::size_t components = 0;  // after removal
  std::size_t removed_components = 0;
  std::size_t removed_component_faces = 0;
  std::size_t split_vertices = 0;  // vertex copies added
  std::size_t unreferenced_vertices = 0;
};

CleanupResult cleanMesh(TriangleMesh& mesh, const CleanupParams& params = {});
// The mesh stage's `cleanup` summary: what was merged, removed and split.
nlohmann::json toJson(const CleanupResult& c);

// Area-weighted vertex normals from the faces (replaces mesh.vertex_normals).
void computeVertexNormals(TriangleMesh& mesh);

// Topology figures used by tests and reports.
struct MeshTopology {
  std::size_t edges = 0, boundary_edges = 0, non_manifold_edges = 0;
  std::size_t inconsistent_edges = 0;  // two faces traversing the edge the same way
  std::size_t non_manifold_vertices = 0;
  std::size_t components = 0;
  // Holes: closed chains of boundary edges (connected sets of them: two holes meeting at
  // one vertex count once). 0 for a watertight mesh.
  std::size_t boundary_loops = 0;
  bool closed() const { return boundary_edges == 0 && non_manifold_edges == 0; }
};
MeshTopology meshTopology(const TriangleMesh& mesh);

}  // namespace wl
