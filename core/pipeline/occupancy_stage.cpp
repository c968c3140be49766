#include "core/pipeline/occupancy_stage.hpp"

#include <octomap/OcTree.h>

#include <chrono>
#include <cmath>
#include <span>

#include "core/common/error.hpp"
#include "core/common/stopwatch.hpp"
#include "core/occupancy/grazing_guard.hpp"
#include "core/occupancy/grid_union.hpp"
#include "core/occupancy/occupancy_export.hpp"
#include "core/occupancy/occupancy_fusion.hpp"
#include "core/occupancy/octree_io.hpp"
#include "core/occupancy/view_directions.hpp"
#include "core/occupancy/voxel_sources.hpp"
#include "core/pipeline/dense_scans.hpp"
#include "core/pipeline/registration_stage.hpp"

namespace wl {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Algorithm 3 line 13: SonarAndVelodyneGrid = OccupancyGrid U OccupancyGridSonar, by the
// sum of log-odds (independent evidence; grid_union.hpp), with the sonar's view
// directions added to the LiDAR's so the mesh stage orients normals below water too.
// sources: which grid's evidence each voxel of the union holds (voxel_sources.hpp),
// decided from the grids before they are merged.
json mergeSonarGrid(StageContext& ctx, octomap::OcTree& tree, ViewDirections& dirs,
                    VoxelSources& sources) {
  const auto t0 = Clock::now();
  const fs::path dir = ctx.upstream(kStageSonar).dir;
  ctx.progress.message("merging the sonar grid");
  const std::unique_ptr<octomap::OcTree> sonar = readOcTreeFile(dir / "tree_sonar.ot");
  sources = unionVoxelSources(tree, *sonar);
  const UnionStats u = mergeOccupancyInto(tree, *sonar, UnionRule::SumLogOdds);
  const ViewDirections sonar_dirs = readViewDirections(dir / "view_dirs_sonar.bin", ctx.progress);
  std::size_t shared = 0;
  for (const auto& [key, v] : sonar_dirs) {
    auto [it, inserted] = dirs.try_emplace(key, v);
    if (!inserted) {
      it->second += v;
      ++shared;
    }
  }
  json j = {{"sonar_tree_nodes", sonar->size()}, {"nodes_before", u.nodes_before},
            {"nodes_after", u.nodes_after},      {"sonar_hit_voxels", sonar_dirs.size()},
            {"hit_voxels_seen_by_both", shared}, {"wall_s", secondsSince(t0)}};
  j.update(toJson(sources));
  return j;
}

}  // namespace

OccupancyParams occupancyParamsFrom(const ParameterSet& p) {
  OccupancyParams o;
  o.voxel_size_m = p.getDouble("voxel_m");
  o.max_range_m = p.getDouble("max_range_m");  // 0 = unlimited, as in the table
  o.prob_hit = p.getDouble("prob_hit");
  o.prob_miss = p.getDouble("prob_miss");
  o.clamp_min = p.getDouble("clamp_min");
  o.clamp_max = p.getDouble("clamp_max");
  o.grazing_clearance_voxels = p.getDouble("grazing_clearance_voxels");
  o.grazing_angle_deg = p.getDouble("grazing_angle_deg");
  o.validate();
  return o;
}

double occupancyThresholdFrom(const ParameterSet& p) {
  const double t = p.getDouble("occupancy_threshold");
  if (!(t > 0.0 && t < 1.0))
    throw UsageError("parameter occupancy_threshold (" +
                     parameterSpec("occupancy_threshold").flag() +
                     ") must be a probability strictly between 0 and 1, got " + std::to_string(t));
  return t;
}

std::unique_ptr<octomap::OcTree> loadOccupancyTree(const fs::path& dir) {
  return readOcTreeFile(dir / "tree.ot");
}

json OccupancyStage::run(StageContext& ctx) {
  const auto t0 = Clock::now();
  const OccupancyParams op = occupancyParamsFrom(ctx.params);
  const RegistrationFiles reg = loadRegistrationFiles(ctx.upstream(kStageRefinement).dir);
  const double dense_max_range_m = ctx.params.getDouble("dense_max_range_m");
  OccupancyFusion fusion(op);
  // The voxels the grazing rule protects, from every scan of the dense cloud (a first
  // pass over the scans; docs/occupancy.md "Grazing rays").
  occupancy_detail::GrazingGuard guard(
      fusion.tree(), {.fine_cell_m = 3 * op.voxel_size_m, .coarse_cell_m = 12 * op.voxel_size_m});
  double guard_s = 0;
  if (op.grazing_clearance_voxels > 0) {
    const auto tn = Clock::now();
    DenseScanStream first(ctx.scans, reg.map_trajectory, reg.map_indices, dense_max_range_m);
    DenseScan scan;
    for (std::size_t k = 0; first.next(scan); ++k) {
      guard.add(scan.points);
      ctx.progress.update(k + 1, first.size(), "surface planes");
      ctx.progress.checkCancelled();
    }
    guard.finish();
    fusion.useGrazingGuard(&guard);
    guard_s = secondsSince(tn);
  }
  DenseScanStream stream(ctx.scans, reg.map_trajectory, reg.map_indices, dense_max_range_m);
  ViewDirections dirs;
  const std::size_t n = stream.size();
  std::uint64_t points = 0;
  double view_s = 0;
  DenseScan scan;
  for (std::size_t k = 0; stream.next(scan); ++k) {
    // This scan's progress (per chunk of rays) mapped into the whole stage.
    Progress scan_progress([&](const std::string&, double f, const std::string&) {
      if (f < 0) return;
      ctx.progress.update(static_cast<std::uint64_t>((k + f) * 1000), n * 1000,
                          "scan " + std::to_string(k + 1) + "/" + std::to_string(n));
    });
    scan_progress.shareCancellation(ctx.progress);  // the fusion's own checks see the cancel
    fusion.insertScan(std::span<const Eigen::Vector3f>(scan.points), scan.origin_m, scan_progress);
    const auto tv = Clock::now();
    addViewDirections(fusion.tree(), scan.points, scan.origin_m, op.max_range_m, dirs);
    view_s += secondsSince(tv);
    points += scan.points.size();
    ctx.progress.update((k + 1) * 1000, n * 1000);
  }
  const OccupancyFusionStats st = fusion.stats();
  const auto tw = Clock::now();
  std::unique_ptr<octomap::OcTree> tree = fusion.releaseTree();
  json sonar_union;
  VoxelSources sources;  // offline: none, every voxel is the LiDAR's
  if (ctx.mode == ReconstructMode::Combined)
    sonar_union = mergeSonarGrid(ctx, *tree, dirs, sources);
  ctx.progress.message("writing the tree");
  writeOcTreeFile(ctx.dir / "tree.ot", *tree);
  writeViewDirections(ctx.dir / "view_dirs.bin", dirs);
  writeVoxelSources(ctx.dir / "voxel_sources.bin", sources);
  const double write_s = secondsSince(tw);
  const OcTreeCounts c = countOcTree(*tree, ctx.progress);
  json summary = {{"voxel_m", op.voxel_size_m},
                  {"max_range_m", op.max_range_m},
                  {"points", points},
                  {"tree_nodes", tree->size()},
                  {"hit_voxels", dirs.size()},
                  {"tree_memory_mb", double(tree->memoryUsage()) / (1024.0 * 1024.0)},
                  {"view_directions_s", view_s},
                  {"grazing_clearance_voxels", op.grazing_clearance_voxels},
                  {"grazing_angle_deg", op.grazing_angle_deg},
                  {"grazing_guard_s", guard_s},
                  {"write_s", write_s},
                  {"compute_wall_s", secondsSince(t0)}};
  summary.update(toJson(st));
  if (!sonar_union.is_null()) summary["sonar_union"] = sonar_union;
  summary.update(guard.summary());
  summary.update(toJson(c, op.voxel_size_m));
  return summary;
}

json OccupancyExportStage::run(StageContext& ctx) {
  const auto t0 = Clock::now();
  const double threshold = occupancyThresholdFrom(ctx.params);
  ctx.progress.update(0, 3, "reading the fused tree");
  std::unique_ptr<octomap::OcTree> tree = loadOccupancyTree(ctx.upstream(kStageOccupancy).dir);
  const double load_s = secondsSince(t0);
  ctx.progress.update(1, 3, "occupied voxels");
  OccupiedVoxels occ = occupiedCentres(*tree, threshold);
  labelVoxelSources(occ, *tree,
                    readVoxelSources(ctx.upstream(kStageOccupancy).dir / "voxel_sources.bin"));
  ctx.progress.update(2, 3, "writing occupancy.ply and occupancy.bt");
  writeOccupancyPly(ctx.dir / "occupancy.ply", occ);
  writeOccupancyBt(ctx.dir / "occupancy.bt", *tree, threshold);
  ctx.progress.update(3, 3);
  std::error_code ec;
  json summary = {{"threshold", threshold},
                  {"bt_bytes", fs::file_size(ctx.dir / "occupancy.bt", ec)},
                  {"load_s", load_s},
                  {"compute_wall_s", secondsSince(t0)}};
  summary.update(toJson(occ));
  return summary;
}

}  // namespace wl
