#include "core/pipeline/mesh_stage.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/common/error.hpp"
#include "core/common/stopwatch.hpp"
#include "core/io/mesh_obj.hpp"
#include "core/io/mesh_stl.hpp"
#include "core/io/ply.hpp"
#include "core/io/ply_vertex_stream.hpp"
#include "core/occupancy/view_directions.hpp"
#include "core/pipeline/dense_scans.hpp"
#include "core/pipeline/occupancy_stage.hpp"
#include "core/pipeline/registration_stage.hpp"
#include "core/surface/mesher_input.hpp"
#include "core/surface/vertex_sources.hpp"

namespace wl {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct BuiltInput {
  MesherInput input;
  double read_s = 0, normals_s = 0;
};

// The surface voxels of occupancy_export's occupancy.ply, with the occupancy stage's
// view directions (view_dirs.bin).
SurfaceVoxels readSurfaceVoxels(StageContext& ctx, const ViewDirections& dirs,
                                MesherInputStats& stats) {
  ctx.progress.checkCancelled();
  const PointCloud occ = readPlyCloud(ctx.upstream(kStageOccupancyExport).dir / "occupancy.ply");
  ctx.progress.checkCancelled();
  return surfaceVoxels(occ.points, dirs, surfaceVoxelParamsFrom(ctx.params), stats, ctx.progress);
}

BuiltInput occupiedVoxels(StageContext& ctx, const RegistrationFiles& reg, const MeshParams& mp,
                          PhasedProgress& phases) {
  BuiltInput b;
  auto t0 = Clock::now();
  phases.phase(0.0, 0.05, "reading occupied voxels");
  const ViewDirections dirs =
      readViewDirections(ctx.upstream(kStageOccupancy).dir / "view_dirs.bin", ctx.progress);
  MesherInputStats stats;
  const SurfaceVoxels surface = readSurfaceVoxels(ctx, dirs, stats);
  b.read_s = secondsSince(t0);
  t0 = Clock::now();
  b.input = occupiedVoxelInput(surface, dirs, reg.trajectory, mp.normals, stats,
                               phases.phase(0.05, 0.2, "normals"));
  if (!b.input.cloud.empty()) b.normals_s = secondsSince(t0);
  return b;
}

// Streams the dense scans (the cloud is never held whole) through FilteredDenseInput.
BuiltInput filteredDense(StageContext& ctx, const RegistrationFiles& reg, const MeshParams& mp,
                         PhasedProgress& phases) {
  BuiltInput b;
  auto t0 = Clock::now();
  Progress& read = phases.phase(0.0, 0.1, "occupancy-filtered dense cloud");
  MesherInputStats stats;
  SurfaceVoxels surface;
  {
    const ViewDirections dirs =
        readViewDirections(ctx.upstream(kStageOccupancy).dir / "view_dirs.bin", ctx.progress);
    read.checkCancelled();
    surface = readSurfaceVoxels(ctx, dirs, stats);
  }
  const double smallest_ball_m = mp.mesher == Mesher::BallPivoting && !mp.radii_m.empty()
                                     ? *std::min_element(mp.radii_m.begin(), mp.radii_m.end())
                                     : 0.0;
  const double voxel_m = surfaceVoxelParamsFrom(ctx.params).voxel_m;
  FilteredDenseInput input(surface, voxel_m, denseThinningCell(voxel_m, smallest_ball_m), stats);
  DenseScanStream stream(ctx.scans, reg.map_trajectory, reg.map_indices,
                         ctx.params.getDouble("dense_max_range_m"));
  DenseScan scan;
  while (stream.next(scan)) {
    read.update(scan.row, stream.size());
    input.add(scan.points, scan.origin_m);
  }
  read.checkCancelled();
  b.read_s = secondsSince(t0);
  t0 = Clock::now();
  b.input = input.finish(reg.trajectory, mp.normals, phases.phase(0.1, 0.25, "normals"));
  if (!b.input.cloud.empty()) b.normals_s = secondsSince(t0);
  return b;
}

// mesh.ply's vertex property `source`. Combined: the source of each vertex's nearest point
// of dense.ply (streamed from the mapped file, never held whole; searched within one voxel
// first, core/surface/vertex_sources.hpp). Offline: dense.ply holds LiDAR points only, so
// every vertex is the LiDAR's without reading it.
json labelVertexSources(StageContext& ctx, TriangleMesh& mesh, Progress& progress) {
  const auto t0 = Clock::now();
  VertexSourceStats st;
  st.vertices = mesh.vertices.size();
  if (ctx.mode != ReconstructMode::Combined) {
    mesh.vertex_source.assign(mesh.vertices.size(), 0);
  } else {
    const fs::path dense = ctx.upstream(kStageDense).dir / "dense.ply";
    const CloudPass pass = [&](const std::function<void(const PointCloud&)>& feed) {
      PlyVertexStream stream(dense);
      PointCloud chunk;
      for (std::uint64_t done = 0; stream.next(chunk); done += chunk.size()) {
        feed(chunk);
        progress.update(done + chunk.size(), stream.size());
      }
    };
    mesh.vertex_source =
        nearestPointSources(mesh.vertices, pass, ctx.params.getDouble("voxel_m"), st, 4, progress);
  }
  json j = toJson(st);
  j["vertex_source_s"] = secondsSince(t0);
  return j;
}

}  // namespace

SurfaceVoxelParams surfaceVoxelParamsFrom(const ParameterSet& p) {
  SurfaceVoxelParams v;
  v.voxel_m = p.getDouble("voxel_m");
  v.min_cluster_voxels = static_cast<std::size_t>(p.getInt("mesh_min_cluster_voxels"));
  v.cluster_reach_voxels = p.getInt("mesh_cluster_reach_voxels");
  return v;
}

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
  const BuiltInput built = input == "filtered_dense" ? filteredDense(ctx, reg, mp, phases)
                                                     : occupiedVoxels(ctx, reg, mp, phases);
  const MesherInput& in = built.input;
  if (in.cloud.size() < 3)
    throw Error("mesh: nothing to mesh: " + std::to_string(in.cloud.size()) +
                " points at occupancy_threshold " +
                std::to_string(ctx.params.getDouble("occupancy_threshold")) +
                " (lower --occupancy-threshold, or --mesher none)");
  const double lo = input == "filtered_dense" ? 0.25 : 0.2;
  MeshResult r = meshCloud(in.cloud, mp, phases.phase(lo, 0.9, mesherName(mp.mesher)));
  if (r.mesh.empty())
    throw Error(std::string("mesh: ") + mesherName(mp.mesher) + " produced no triangles from " +
                std::to_string(in.cloud.size()) + " points" +
                (mp.mesher == Mesher::BallPivoting ? " (try larger --bpa-radii-m)" : ""));
  const json sources = labelVertexSources(ctx, r.mesh, phases.phase(0.9, 0.95, "vertex sources"));
  phases.phase(0.95, 1.0, "writing mesh.ply");
  const auto tw = Clock::now();
  writePlyMesh(ctx.dir / "mesh.ply", r.mesh);
  const double write_s = secondsSince(tw);
  ctx.progress.update(1000, 1000);
  json summary = toJson(r);
  summary.update(toJson(in.stats));
  summary.update(sources);
  summary.update({{"mesher", mesherName(mp.mesher)},
                  {"mesh_input", input},
                  {"read_s", built.read_s},
                  {"normals_s", built.normals_s},
                  {"write_s", write_s},
                  {"compute_wall_s", secondsSince(t0)}});
  return summary;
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
  if (!formats.obj) {
    fs::remove(obj, ec);
    fs::remove(out_dir / "mesh.mtl", ec);
  }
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
    const fs::path mtl = writeObjMesh(obj, mesh);
    written.push_back(obj);
    written.push_back(mtl);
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
