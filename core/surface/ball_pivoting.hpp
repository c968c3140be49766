#pragma once
// Ball pivoting (Bernardini, Mittleman, Rushmeier, Silva, Taubin: "The Ball-Pivoting
// Algorithm for Surface Reconstruction", IEEE TVCG 5(4), 1999), with several radii in
// increasing order: a ball of radius r rolls over the oriented points; every triangle
// whose three vertices it touches while containing no other point is kept.
//
// Parallel by spatial partition (docs/surface.md): the cloud is cut into cubic blocks of
// grid cells; every block runs its own advancing front (seeds, pivots, joins, glues) on
// its own vertices concurrently, deferring any pivot whose ball first touches a point of
// another block. A serial seam pass then grows those deferred edges across the block
// faces with the same front code. The result does not depend on the number of threads.
// Output: consistently oriented (normals side out), edge-manifold; vertices where two
// fans meet only at a point can occur and are split by cleanMesh().
#include <cstddef>
#include <vector>

#include "core/common/progress.hpp"
#include "core/geometry/mesh.hpp"
#include "core/geometry/point_cloud.hpp"

namespace wl {

struct BallPivotingParams {
  std::vector<double> radii_m;  // ball radii, metres; used in increasing order
  int block_cells = 0;          // block side in grid cells (2r); 0 = automatic
  bool parallel = true;         // false: blocks one after the other (same result)
};

struct BallPivotingResult {
  // vertices / vertex_normals: the input points and normals, in input order (unused
  // points included: cleanMesh() drops them); faces oriented so the normals face out.
  TriangleMesh mesh;
  std::vector<std::size_t> faces_per_radius;
  std::size_t seeds = 0;
  std::size_t seam_faces = 0;      // triangles made by the serial seam passes
  std::size_t boundary_edges = 0;  // edges with one triangle at the end
  std::size_t blocks = 0;          // blocks of the first radius
  std::size_t used_points = 0;
  double wall_s = 0, parallel_s = 0, seam_s = 0;
};

// Needs cloud.normals (oriented; see normals.hpp). Throws UsageError without normals or
// with no / non-positive radii.
BallPivotingResult ballPivoting(const PointCloud& cloud, const BallPivotingParams& params,
                                Progress& progress);

// A ball radius from the cloud's mean nearest-neighbour spacing (Open3D / MeshLab habit:
// about twice the spacing), estimated on a sample of the points.
double estimateBallRadius(const PointCloud& cloud, double spacing_factor = 2.0);

}  // namespace wl
