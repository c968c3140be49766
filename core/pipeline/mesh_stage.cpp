#include "core/pipeline/mesh_stage.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "core/common/error.hpp"
#include "core/common/stopwatch.hpp"
#include "core/io/mesh_obj.hpp"
#include "core/io/mesh_stl.hpp"
#include "core/io/ply.hpp"
#include "core/occupancy/voxel_components.hpp"
#include "core/pipeline/dense_scans.hpp"
#include "core/pipeline/occupancy_stage.hpp"
#include "core/pipeline/registration_stage.hpp"
#include "core/surface/cell_thinning.hpp"

namespace wl {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Key of the OctoMap voxel containing p (an empty tree of the fusion's resolution
// computes exactly the fused tree's keys).
class VoxelKeys {
 public:
  explicit VoxelKeys(double voxel_m) : tree_(voxel_m) {}
  bool key(const Eigen::Vector3f& p, std::uint64_t& out) const {
    octomap::OcTreeKey k;
    if (!tree_.coordToKeyChecked(octomap::point3d(p.x(), p.y(), p.z()), k)) return false;
    out = packOcTreeKey(k[0], k[1], k[2]);
    return true;
  }

 private:
  octomap::OcTree tree_;
};

Eigen::Vector3d nearestOrigin(const Trajectory& trajectory, const Eigen::Vector3f& p) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  for (const auto& s : trajectory) {
    const double d = (s.pose.translation() - p.cast<double>()).squaredNorm();
    if (d < best) {
      best = d;
      o = s.pose.translation();
    }
  }
  return o;
}

struct MesherInput {
  PointCloud cloud;                       // with oriented normals
  std::size_t orientation_fallbacks = 0;  // voxels oriented toward the nearest pose instead
  std::size_t degenerate_normals = 0;
  std::size_t occupied_voxels = 0;       // at the threshold (occupancy.ply)
  std::size_t unhit_voxels = 0;          // left out: no ray ended in them
  std::size_t small_cluster_voxels = 0;  // left out: mesh_min_cluster_voxels
  std::size_t filtered_points = 0;       // filtered_dense: dense points in surface voxels
  double thinning_cell_m = 0;            // filtered_dense: their thinning cell
  double read_s = 0, normals_s = 0;
};

// The occupied voxels that can be surface: occupancy.ply's centres (at the threshold)
// without
//  - voxels no ray ended in: below prob_miss a threshold also takes voxels that only
//    rays passed through (observed free a few times); they are free space, not surface;
//  - voxels in clusters of fewer than mesh_min_cluster_voxels (two voxels joined when
//    at most mesh_cluster_reach_voxels apart on every axis): sparse
//    spurious returns (foam and glints on the water) far from the structure, which
//    Poisson would otherwise inflate into blobs metres from any truth surface.
struct SurfaceVoxels {
  std::vector<Eigen::Vector3f> centres;
  std::vector<std::uint64_t> keys;
};
SurfaceVoxels surfaceVoxels(StageContext& ctx, const ViewDirections& dirs, MesherInput& in) {
  ctx.progress.checkCancelled();
  const VoxelKeys keys(ctx.params.getDouble("voxel_m"));
  const PointCloud occ = readPlyCloud(ctx.upstream(kStageOccupancyExport).dir / "occupancy.ply");
  in.occupied_voxels = occ.size();
  SurfaceVoxels hit;
  hit.centres.reserve(occ.size());
  hit.keys.reserve(occ.size());
  ctx.progress.checkCancelled();
  for (const auto& c : occ.points) {
    std::uint64_t k = 0;
    if (!keys.key(c, k) || !dirs.count(k)) {
      ++in.unhit_voxels;
      continue;
    }
    hit.centres.push_back(c);
    hit.keys.push_back(k);
  }
  std::vector<char> keep;
  const auto min_cluster = static_cast<std::size_t>(ctx.params.getInt("mesh_min_cluster_voxels"));
  in.small_cluster_voxels = keepLargeComponents(
      hit.keys, min_cluster, ctx.params.getInt("mesh_cluster_reach_voxels"), keep, ctx.progress);
  if (in.small_cluster_voxels == 0) return hit;
  SurfaceVoxels out;
  for (std::size_t i = 0; i < keep.size(); ++i)
    if (keep[i]) {
      out.centres.push_back(hit.centres[i]);
      out.keys.push_back(hit.keys[i]);
    }
  return out;
}

// mesh_input = occupied_voxels: the surface voxels' centres, each normal facing the mean
// direction toward the sensors whose rays ended in that voxel.
MesherInput occupiedVoxelInput(StageContext& ctx, const RegistrationFiles& reg,
                               const MeshParams& mp, PhasedProgress& phases) {
  MesherInput in;
  auto t0 = Clock::now();
  phases.phase(0.0, 0.05, "reading occupied voxels");
  const ViewDirections dirs =
      readViewDirections(ctx.upstream(kStageOccupancy).dir / "view_dirs.bin", ctx.progress);
  in.cloud.points = surfaceVoxels(ctx, dirs, in).centres;
  in.read_s = secondsSince(t0);
  if (in.cloud.empty()) return in;

  t0 = Clock::now();
  in.degenerate_normals =
      estimateNormals(in.cloud, mp.normals, phases.phase(0.05, 0.2, "normals")).degenerate;
  const VoxelKeys keys(ctx.params.getDouble("voxel_m"));
  std::vector<Eigen::Vector3f> origin(in.cloud.size());
  for (std::size_t i = 0; i < in.cloud.size(); ++i) {
    const Eigen::Vector3f& c = in.cloud.points[i];
    std::uint64_t k = 0;
    auto it = keys.key(c, k) ? dirs.find(k) : dirs.end();
    if (it != dirs.end() && it->second.squaredNorm() > 0) {
      origin[i] = c + it->second.normalized();
    } else {  // directions summing to zero (hits from opposite sides)
      origin[i] = nearestOrigin(reg.trajectory, c).cast<float>();
      ++in.orientation_fallbacks;
    }
  }
  orientNormalsToward(in.cloud, origin);
  in.normals_s = secondsSince(t0);
  return in;
}

// Cell of the filtered_dense thinning (docs/pipeline.md "Mesh", thinning): half the
// occupancy voxel (two samples per voxel along a surface: the finest detail the filter
// decides on, at the sampling rate Nyquist asks for), for BPA also at most half the
// smallest ball radius (samples well within one ball: it must not fall through).
double denseThinningCell(const ParameterSet& p, const MeshParams& mp) {
  double cell_m = 0.5 * p.getDouble("voxel_m");
  if (mp.mesher == Mesher::BallPivoting && !mp.radii_m.empty())
    cell_m = std::min(cell_m, 0.5 * *std::min_element(mp.radii_m.begin(), mp.radii_m.end()));
  return cell_m;
}

// mesh_input = filtered_dense: the dense points whose voxel is occupied at the threshold,
// thinned to one centroid per cell of denseThinningCell() (the cloud streamed scan by
// scan is never held in full), each normal facing the mean direction toward the sensors
// that saw the cell's points.
MesherInput filteredDenseInput(StageContext& ctx, const RegistrationFiles& reg,
                               const MeshParams& mp, PhasedProgress& phases) {
  MesherInput in;
  auto t0 = Clock::now();
  Progress& read = phases.phase(0.0, 0.1, "occupancy-filtered dense cloud");
  const VoxelKeys keys(ctx.params.getDouble("voxel_m"));
  std::unordered_set<std::uint64_t> occupied;
  {
    const ViewDirections dirs =
        readViewDirections(ctx.upstream(kStageOccupancy).dir / "view_dirs.bin", ctx.progress);
    read.checkCancelled();
    const SurfaceVoxels sv = surfaceVoxels(ctx, dirs, in);
    occupied.insert(sv.keys.begin(), sv.keys.end());
  }
  CellThinning thin(denseThinningCell(ctx.params, mp));
  DenseScanStream stream(ctx.scans, reg.map_trajectory, reg.map_indices,
                         ctx.params.getDouble("dense_max_range_m"));
  DenseScan scan;
  while (stream.next(scan)) {
    read.update(scan.row, stream.size());
    const Eigen::Vector3f origin = scan.origin_m.cast<float>();
    std::uint64_t k = 0;
    for (const auto& p : scan.points)
      if (keys.key(p, k) && occupied.count(k)) {
        ++in.filtered_points;
        thin.add(p, (origin - p).normalized());
      }
  }
  read.checkCancelled();
  CellThinning::Result cells = thin.result();
  in.cloud.points = std::move(cells.points);
  in.thinning_cell_m = thin.cellSize();
  in.read_s = secondsSince(t0);
  if (in.cloud.empty()) return in;
  t0 = Clock::now();
  in.degenerate_normals =
      estimateNormals(in.cloud, mp.normals, phases.phase(0.1, 0.25, "normals")).degenerate;
  std::vector<Eigen::Vector3f> origin(in.cloud.size());
  for (std::size_t i = 0; i < in.cloud.size(); ++i) {
    const Eigen::Vector3f& c = in.cloud.points[i];
    if (cells.view_dirs[i].squaredNorm() > 1e-12f) {
      origin[i] = c + cells.view_dirs[i].normalized();
    } else {  // seen from opposite sides in equal measure
      origin[i] = nearestOrigin(reg.trajectory, c).cast<float>();
      ++in.orientation_fallbacks;
    }
  }
  orientNormalsToward(in.cloud, origin);
  in.normals_s = secondsSince(t0);
  return in;
}

}  // namespace

MeshParams meshParamsFrom(const ParameterSet& p) {
  MeshParams m;
  m.mesher = mesherFromString(p.getString("mesher"));  // "none" is a UsageError here
  m.radii_m = p.getList("bpa_radii_m");
  for (std::size_t i = 1; i < m.radii_m.size(); ++i)
    if (m.radii_m[i] < m.radii_m[i - 1])
      throw UsageError("parameter bpa_radii_m (" + parameterSpec("bpa_radii_m").flag() +
                       ") must list the radii smallest first");
  m.poisson.depth = p.getInt("poisson_depth");
  m.poisson.point_weight = p.getDouble("poisson_point_weight");
  m.poisson.density_trim_quantile = p.getDouble("poisson_trim_quantile");
  m.poisson.threads = p.getInt("threads");
  // Both mesher inputs are no denser than one sample per occupied voxel on a surface.
  m.poisson.min_trim_distance_m = p.getDouble("voxel_m");
  m.poisson.trim_distance_m = p.getDouble("poisson_trim_distance_m");  // 0 = automatic
  m.normals.k_neighbours = p.getInt("normal_neighbours");
  return m;
}

json MeshStage::run(StageContext& ctx) {
  const auto t0 = Clock::now();
  const MeshParams mp = meshParamsFrom(ctx.params);
  const std::string input = ctx.params.getString("mesh_input");
  const RegistrationFiles reg = loadRegistrationFiles(ctx.upstream(kStageRefinement).dir);
  PhasedProgress phases(ctx.progress);
  MesherInput in = input == "filtered_dense" ? filteredDenseInput(ctx, reg, mp, phases)
                                             : occupiedVoxelInput(ctx, reg, mp, phases);
  if (in.cloud.size() < 3)
    throw Error("mesh: nothing to mesh: " + std::to_string(in.cloud.size()) +
                " points at occupancy_threshold " +
                std::to_string(ctx.params.getDouble("occupancy_threshold")) +
                " (lower --occupancy-threshold, or --mesher none)");
  const double lo = input == "filtered_dense" ? 0.25 : 0.2;
  MeshResult r = meshCloud(in.cloud, mp, phases.phase(lo, 0.95, mesherName(mp.mesher)));
  if (r.mesh.empty())
    throw Error(std::string("mesh: ") + mesherName(mp.mesher) + " produced no triangles from " +
                std::to_string(in.cloud.size()) + " points" +
                (mp.mesher == Mesher::BallPivoting ? " (try larger --bpa-radii-m)" : ""));
  phases.phase(0.95, 1.0, "writing mesh.ply");
  const auto tw = Clock::now();
  writePlyMesh(ctx.dir / "mesh.ply", r.mesh);
  const double write_s = secondsSince(tw);
  ctx.progress.update(1000, 1000);
  const MeshTopology topo = meshTopology(r.mesh);
  const CleanupResult& c = r.cleanup;
  return {{"mesher", mesherName(mp.mesher)},
          {"mesh_input", input},
          {"input_points", r.input_points},
          {"used_points", r.used_points},
          {"vertices", r.mesh.vertexCount()},
          {"faces", r.mesh.faceCount()},
          {"area_m2", r.mesh.area()},
          {"components", topo.components},
          {"boundary_edges", topo.boundary_edges},
          {"non_manifold_edges", topo.non_manifold_edges},
          {"radii_m", r.radii_m},
          {"degenerate_normals", in.degenerate_normals},
          {"orientation_fallbacks", in.orientation_fallbacks},
          {"occupied_voxels", in.occupied_voxels},
          {"unhit_voxels_dropped", in.unhit_voxels},
          {"small_cluster_voxels_dropped", in.small_cluster_voxels},
          {"filtered_dense_points", in.filtered_points},
          {"thinning_cell_m", in.thinning_cell_m},
          {"cleanup",
           {{"merged_vertices", c.merged_vertices},
            {"degenerate_faces", c.degenerate_faces},
            {"duplicate_faces", c.duplicate_faces},
            {"non_manifold_faces", c.non_manifold_faces},
            {"removed_components", c.removed_components},
            {"removed_component_faces", c.removed_component_faces},
            {"split_vertices", c.split_vertices}}},
          {"read_s", in.read_s},
          {"normals_s", in.normals_s},
          {"mesh_s", r.mesh_s},
          {"cleanup_s", r.cleanup_s},
          {"write_s", write_s},
          {"compute_wall_s", secondsSince(t0)}};
}

MeshExportFormats meshExportFormatsFrom(const std::vector<std::string>& names) {
  MeshExportFormats f;
  for (const auto& n : names) {
    if (n == "obj")
      f.obj = true;
    else if (n == "stl")
      f.stl = true;
    else if (n != "ply")
      throw UsageError("--export takes obj, stl (or ply, always written), not '" + n + "'");
  }
  return f;
}

std::vector<fs::path> writeMeshExports(const fs::path& out_dir, const MeshExportFormats& formats,
                                       Progress& progress) {
  const fs::path ply = out_dir / "mesh.ply", obj = out_dir / "mesh.obj", stl = out_dir / "mesh.stl";
  std::error_code ec;
  if (!formats.obj) fs::remove(obj, ec);
  if (!formats.stl) fs::remove(stl, ec);
  std::vector<fs::path> written;
  if (!formats.any()) return written;
  if (!fs::exists(ply))
    throw Error("--export: " + ply.string() + " was not produced (is --mesher none?)");
  progress.setStage("export");
  progress.update(0, 3, "reading mesh.ply");
  const TriangleMesh mesh = readPlyMesh(ply);
  if (formats.obj) {
    progress.update(1, 3, "writing mesh.obj");
    writeObjMesh(obj, mesh);
    written.push_back(obj);
  }
  if (formats.stl) {
    progress.update(2, 3, "writing mesh.stl");
    writeStlMesh(stl, mesh);
    written.push_back(stl);
  }
  progress.update(3, 3);
  return written;
}

}  // namespace wl
