#pragma once
// Stages "occupancy" (Algorithm 2 line 10 of the seed paper: OccupancyGrid =
// Octomap(DenseMergedData)) and "occupancy_export" (the occupied-probability threshold,
// Figs. 13/14/18).
//
// occupancy: streams the dense cloud scan by scan (DenseScanStream: the points of
// dense.ply, regenerated from the scan files with the registered poses, never all in
// memory) into core/occupancy's OccupancyFusion, each scan's rays cast from that scan's
// sensor origin. Cache folder: tree.ot (OctoMap's full format: every node's log-odds,
// so any threshold can be applied later), view_dirs.bin (per voxel hit, the sum of
// unit vectors from the hit toward the sensors that saw it: the mesh stage orients
// normals with it) and voxel_sources.bin (combined: the voxels whose occupied evidence is
// the sonar's or both grids'; core/occupancy/voxel_sources.hpp; offline: empty). Nothing
// is published: both outputs depend on the threshold.
//
// occupancy_export: reads tree.ot, applies occupancy_threshold, writes occupancy.ply
// (occupied voxel centres with `source` (0 LiDAR, 1 sonar, 2 both) and `probability`)
// and occupancy.bt (a plain OcTree) (OctoMap binary, opens
// in octovis). Its hash holds only the threshold and the fusion's hash, so changing the
// threshold re-runs this stage and the mesh, never the fusion.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <unordered_map>

#include "core/occupancy/occupancy_params.hpp"
#include "core/occupancy/view_directions.hpp"
#include "core/pipeline/stage.hpp"

namespace octomap {
class OcTree;
}

namespace wl {

// voxel_m, max_range_m (0 = unlimited), prob_hit, prob_miss, clamp_min, clamp_max.
OccupancyParams occupancyParamsFrom(const ParameterSet& p);
// occupancy_threshold, checked to be a probability in (0, 1) (UsageError naming the flag).
double occupancyThresholdFrom(const ParameterSet& p);

// The fused tree of an occupancy stage folder (tree.ot, core/occupancy/octree_io.hpp).
// InputError when unreadable.
std::unique_ptr<octomap::OcTree> loadOccupancyTree(const std::filesystem::path& stage_dir);

class OccupancyStage : public Stage {
 public:
  std::string name() const override { return kStageOccupancy; }
  // dense: its dense_max_range_m decides which points are fused (as in dense.ply).
  // combined: the sonar stage's grid is merged in (Algorithm 3 line 13).
  std::vector<std::string> inputs(ReconstructMode m) const override {
    if (m == ReconstructMode::Combined) return {kStageRefinement, kStageDense, kStageSonar};
    return {kStageRefinement, kStageDense};
  }
  bool runsIn(ReconstructMode m, const ParameterSet&) const override {
    return m != ReconstructMode::Online;
  }
  // 2: voxel_sources.bin beside the tree (which grid's evidence each voxel holds).
  std::string revision() const override { return "2"; }
  std::vector<std::string> outputs() const override { return {}; }
  nlohmann::json run(StageContext& ctx) override;
};

class OccupancyExportStage : public Stage {
 public:
  std::string name() const override { return kStageOccupancyExport; }
  std::vector<std::string> inputs(ReconstructMode) const override { return {kStageOccupancy}; }
  bool runsIn(ReconstructMode m, const ParameterSet&) const override {
    return m != ReconstructMode::Online;
  }
  // 2: occupancy.ply gains the vertex property `source`.
  std::string revision() const override { return "2"; }
  std::vector<std::string> outputs() const override { return {"occupancy.bt", "occupancy.ply"}; }
  nlohmann::json run(StageContext& ctx) override;
};

}  // namespace wl
