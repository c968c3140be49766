#pragma once
// Stage "mesh" (seed paper Sec. 4.2, Figs. 13-16): the mesher input is either the
// occupied voxel centres of occupancy_export (the paper's input, mesh_input =
// occupied_voxels) or the occupancy-filtered dense cloud (filtered_dense: the dense
// points whose voxel is occupied at the threshold, streamed from the scans and thinned
// to one centroid per cell of half a voxel: core/surface/cell_thinning). Normals by
// local PCA (core/surface), each oriented toward the sensors that saw the point (a voxel
// centre: the mean direction toward the sensors whose rays ended in it, recorded by the
// occupancy stage; a thinned dense point: the mean direction toward the sensor origins
// of its cell's points), then ball pivoting or
// screened Poisson and clean-up (core/surface meshCloud). Writes mesh.ply (binary PLY) with
// the vertex property `source` (0 LiDAR, 1 sonar: combined, the source of the vertex's
// nearest dense.ply point; offline, 0).
//
// --export obj,stl (waterline-cli reconstruct) is applied after the run by
// writeMeshExports(): mesh.obj / mesh.stl are written from the published mesh.ply.
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/progress.hpp"
#include "core/pipeline/stage.hpp"
#include "core/surface/mesher.hpp"
#include "core/surface/mesher_input.hpp"

namespace wl {

// mesher (bpa|poisson; UsageError for none), bpa_radii_m, poisson_*, normal_neighbours.
MeshParams meshParamsFrom(const ParameterSet& p);
// voxel_m, mesh_min_cluster_voxels, mesh_cluster_reach_voxels.
SurfaceVoxelParams surfaceVoxelParamsFrom(const ParameterSet& p);

class MeshStage : public Stage {
 public:
  std::string name() const override { return kStageMesh; }
  std::vector<std::string> inputs(ReconstructMode) const override {
    return {kStageRefinement, kStageDense, kStageOccupancy, kStageOccupancyExport};
  }
  bool runsIn(ReconstructMode m, const ParameterSet& p) const override {
    return m != ReconstructMode::Online && p.getString("mesher") != "none";
  }
  // 2: mesher input without never-hit voxels and small clusters (mesh_min_cluster_voxels);
  //    Poisson trimmed no closer than one voxel.
  // 3: filtered_dense thinned to one centroid per cell of half a voxel (and at most half
  //    the smallest BPA radius), normals facing the cell's mean view direction.
  // 4: mesh.ply's vertex property `source` (combined: of the nearest dense.ply point).
  // 5: ball pivoting's automatic block size and Poisson's solver threads no longer follow
  //    --threads (a mesh cached by a run of another --threads may differ).
  std::string revision() const override { return "5"; }
  std::vector<std::string> outputs() const override { return {"mesh.ply"}; }
  nlohmann::json run(StageContext& ctx) override;
};

// Extra mesh formats next to mesh.ply in an output folder.
struct MeshExportFormats {
  bool obj = false;
  bool stl = false;
  bool any() const { return obj || stl; }
};
// From "obj", "stl" (and "ply", always written): UsageError naming anything else.
MeshExportFormats meshExportFormatsFrom(const std::vector<std::string>& names);

// Writes out_dir/mesh.obj and/or mesh.stl (atomically) from out_dir/mesh.ply and removes
// the ones not asked for, so the folder never holds a mesh of an earlier run. Returns the
// files written. Error when a format is asked for and out_dir has no mesh.ply.
std::vector<std::filesystem::path> writeMeshExports(const std::filesystem::path& out_dir,
                                                    const MeshExportFormats& formats,
                                                    Progress& progress = Progress::null());

}  // namespace wl
