#pragma once
// Screened Poisson surface reconstruction (Kazhdan & Hoppe, "Screened Poisson Surface
// Reconstruction", ACM TOG 32(3), 2013) through PCL's pcl::Poisson (Kazhdan's
// PoissonRecon code shipped in PCL's poisson4; OpenMP-parallel), chosen over CGAL's and
// our own by the benchmark (docs/surface.md). PCL's wrapper returns no per-vertex
// sample density, so the density trimming is ours: a vertex is removed when it is
// farther than trim_distance_m from every input sample, or when the number of samples
// within one leaf cell of it is below the density_trim_quantile of those counts.
#include <cstddef>

#include "core/common/progress.hpp"
#include "core/geometry/mesh.hpp"
#include "core/geometry/point_cloud.hpp"

namespace wl {

struct PoissonParams {
  int depth = 10;                 // octree depth: leaf = extent * scale / 2^depth
  double point_weight = 4.0;      // screening weight (0: unscreened Poisson)
  double samples_per_node = 1.5;  // minimum samples per octree leaf
  double scale = 1.1;             // reconstruction cube / bounding cube
  // Vertices farther than this from every sample are dropped. 0: automatic (2 leaf cells,
  // at least min_trim_distance_m); infinity: no distance trimming.
  double trim_distance_m = 0;
  // With trim_distance_m = 0, the distance is at least this: the input's own sample
  // spacing (the pipeline: the voxel size). Between samples spaced s apart the surface
  // is up to ~0.7-0.9 s from every sample, so a trim of 2 leaves finer than s would cut
  // the surface to shreds (a small structure at fixed depth has leaves of ~2 cm).
  double min_trim_distance_m = 0;
  double density_trim_quantile = 0.05;  // 0..1 share of lowest-density vertices removed (0: none)
  // No thread count: PCL's solver sums in an order that follows its number of threads, so
  // a mesh made with two would differ from one made with one (docs/reliability.md
  // "Determinism"); the solve always runs on one thread, as it did by default.
};

struct PoissonResult {
  TriangleMesh mesh;  // with area-weighted vertex normals
  double leaf_size_m = 0;
  std::size_t raw_vertices = 0, raw_faces = 0;
  std::size_t trimmed_vertices = 0;
  double solve_s = 0, trim_s = 0, wall_s = 0;
};

// Needs oriented normals. Cancellation is checked every 100 ms; PCL's solver itself
// cannot be interrupted (no callback, no abort flag), so the solve runs on its own
// thread and a cancelled call returns at once (CancelledError) while the abandoned solve
// finishes in the background and is dropped. A later call first waits (cancellably,
// reporting "waiting for a cancelled Poisson solve") until no abandoned solve is left,
// so cancel-and-restart never runs two solves side by side.
PoissonResult poissonReconstruct(const PointCloud& cloud, const PoissonParams& params,
                                 Progress& progress);

// Number of PCL Poisson solves still running (abandoned ones included); e.g. for a
// test or an application that wants them finished before it exits.
std::size_t poissonSolvesRunning();

// The trimming step alone (exposed for tests): removes vertices of mesh farther than
// max_distance_m (> 0) from the samples, or below the density quantile (counts of samples
// within density_radius_m). Returns the number of vertices removed.
std::size_t trimBySamples(TriangleMesh& mesh, const PointCloud& samples, double max_distance_m,
                          double density_radius_m, double density_quantile);

}  // namespace wl
