#pragma once
// Parameters of the OctoMap fusion (seed paper Sec. 4.2: "the voxel size and the
// probability threshold given in the OctoMap algorithm are important"). Defaults are the
// pipeline's (its parameter table, core/pipeline/parameter_table.cpp, shows these): the
// paper's 8 cm voxel, a 60 m ray limit and OctoMap 1.9's sensor model except prob_miss
// (docs/occupancy.md: 0.47 instead of 0.4).
#include <memory>

namespace octomap {
class OcTree;
}

namespace wl {

struct OccupancyParams {
  double voxel_size_m = 0.08;  // OcTree resolution (Figs. 13-16: "Cell-size=8cm")
  double max_range_m = 60.0;   // rays longer than this are cut and end free; 0: no limit
  double prob_hit = 0.7;       // P(occupied | endpoint in voxel)
  double prob_miss = 0.47;     // P(occupied | ray passes through voxel); OctoMap's: 0.4
  double clamp_min = 0.1192;   // log-odds clamping (OctoMap defaults)
  double clamp_max = 0.971;
  double occupied_threshold = 0.5;  // the tree's own isNodeOccupied() threshold
  // The grazing rule (docs/occupancy.md "Grazing rays"), with the dense cloud's surface
  // planes given to the fusion: a ray meeting a plane at less than grazing_angle_deg does
  // not free the voxels within grazing_clearance_voxels of it. 0, or no planes: OctoMap's
  // update.
  double grazing_clearance_voxels = 1.0;
  double grazing_angle_deg = 20.0;

  // Throws wl::UsageError naming the first impossible value.
  void validate() const;
  // max_range_m in OctoMap's own convention (insertPointCloud: < 0 = no limit).
  double octomapMaxRange() const { return max_range_m > 0 ? max_range_m : -1.0; }
};

// An empty octomap::OcTree configured with these parameters (validated first).
std::unique_ptr<octomap::OcTree> makeOcTree(const OccupancyParams& params);

}  // namespace wl
