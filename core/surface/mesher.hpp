#pragma once
// The one entry point that turns a cloud into a mesh, used by the pipeline and by
// `waterline-cli mesh`: normals (estimated when absent), ball pivoting or screened
// Poisson, then clean-up.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/common/progress.hpp"
#include "core/geometry/mesh.hpp"
#include "core/geometry/point_cloud.hpp"
#include "core/surface/ball_pivoting.hpp"
#include "core/surface/mesh_cleanup.hpp"
#include "core/surface/normals.hpp"
#include "core/surface/poisson.hpp"

namespace wl {

enum class Mesher { BallPivoting, Poisson };
Mesher mesherFromString(const std::string& name);  // "bpa" | "poisson"; UsageError otherwise
const char* mesherName(Mesher m);

struct MeshParams {
  Mesher mesher = Mesher::Poisson;
  // Ball radii (metres), smallest first. Empty: {1, 2, 4} x the factor x the mean point
  // spacing (waterline-cli mesh's default).
  std::vector<double> radii_m = {0.1, 0.16, 0.24};
  double auto_radius_spacing_factor = 2.0;
  PoissonParams poisson;
  NormalParams normals;
  bool reestimate_normals = false;  // ignore the cloud's normals
  // Normals estimated here face this point; without it, away from the cloud's centroid
  // (right for a closed object; the pipeline orients toward the sensor origins itself).
  std::optional<Eigen::Vector3d> viewpoint;
  // Clean-up after meshing; components of fewer than 5 faces are noise for BPA.
  CleanupParams cleanup{.merge_distance_m = 0.0, .min_component_faces = 5};
};

struct MeshResult {
  TriangleMesh mesh;
  bool normals_estimated = false;
  std::vector<double> radii_m;  // the radii used (BPA)
  CleanupResult cleanup;
  std::size_t input_points = 0, used_points = 0;
  double normals_s = 0, mesh_s = 0, cleanup_s = 0, wall_s = 0;
};

// Throws UsageError for impossible parameters or an empty cloud; CancelledError when
// progress is cancelled.
MeshResult meshCloud(const PointCloud& cloud, const MeshParams& params, Progress& progress);

// The mesh stage's figures of a result (report.json, docs/contract.md): input_points,
// used_points, vertices, faces, area_m2, the topology (components, boundary_edges,
// non_manifold_edges), radii_m, cleanup, mesh_s and cleanup_s.
nlohmann::json toJson(const MeshResult& r);

}  // namespace wl
