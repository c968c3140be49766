#include "core/occupancy/occupancy_params.hpp"

#include <octomap/OcTree.h>

#include <cmath>
#include <string>

#include "core/common/error.hpp"

namespace wl {

namespace {

void requireProbability(double p, const char* name, bool open_interval) {
  const bool ok = open_interval ? (p > 0.0 && p < 1.0) : (p >= 0.0 && p <= 1.0);
  if (!std::isfinite(p) || !ok)
    throw UsageError(std::string("occupancy: ") + name + " must be a probability in " +
                     (open_interval ? "(0, 1)" : "[0, 1]") + ", got " + std::to_string(p));
}

}  // namespace

void OccupancyParams::validate() const {
  // OctoMap keys are 16 bit: the map spans 65536 voxels per axis around the origin.
  if (!std::isfinite(voxel_size_m) || voxel_size_m < 1e-4 || voxel_size_m > 100.0)
    throw UsageError("occupancy: voxel_size_m must be in [0.0001, 100] m, got " +
                     std::to_string(voxel_size_m));
  if (!std::isfinite(max_range_m) || max_range_m < 0)
    throw UsageError("occupancy: max_range_m must be finite and >= 0 (0 = no limit), got " +
                     std::to_string(max_range_m));
  if (!std::isfinite(grazing_clearance_voxels) || grazing_clearance_voxels < 0 ||
      grazing_clearance_voxels > 100)
    throw UsageError("occupancy: grazing_clearance_voxels must be in [0, 100], got " +
                     std::to_string(grazing_clearance_voxels));
  if (!std::isfinite(grazing_angle_deg) || grazing_angle_deg < 0 || grazing_angle_deg > 90)
    throw UsageError("occupancy: grazing_angle_deg must be in [0, 90], got " +
                     std::to_string(grazing_angle_deg));
  requireProbability(prob_hit, "prob_hit", true);
  requireProbability(prob_miss, "prob_miss", true);
  requireProbability(clamp_min, "clamp_min", true);
  requireProbability(clamp_max, "clamp_max", true);
  requireProbability(occupied_threshold, "occupied_threshold", true);
  if (prob_hit < 0.5)
    throw UsageError("occupancy: prob_hit must be >= 0.5 (a hit is evidence of occupancy)");
  if (prob_miss > 0.5)
    throw UsageError(
        "occupancy: prob_miss must be <= 0.5 (a pass-through is evidence of free space)");
  if (!(clamp_min < 0.5 && clamp_max > 0.5))
    throw UsageError("occupancy: clamping needs clamp_min < 0.5 < clamp_max");
}

std::unique_ptr<octomap::OcTree> makeOcTree(const OccupancyParams& params) {
  params.validate();
  auto tree = std::make_unique<octomap::OcTree>(params.voxel_size_m);
  tree->setProbHit(params.prob_hit);
  tree->setProbMiss(params.prob_miss);
  tree->setClampingThresMin(params.clamp_min);
  tree->setClampingThresMax(params.clamp_max);
  tree->setOccupancyThres(params.occupied_threshold);
  return tree;
}

}  // namespace wl
