#pragma once
// Sonar occupancy (seed paper Algorithm 3 line 12; docs/sonar.md "Occupancy"): every
// beam's footprint inserted from the sonar's own position into an OctoMap tree with the
// sonar's own log-odds. A beam frees the voxels before its first return and marks the
// return occupied; nothing behind the return is touched (the sonar cannot see there). A
// beam without a return frees up to where it stops seeing (its range or the surface).
//
// Evidence is counted once per pose interval: updates are collected while the sonar
// stays within interval_m and interval_deg of where the interval began, then each voxel
// is updated once (occupied wins over free), as OctoMap updates a voxel once per scan. A
// vehicle that sits still therefore adds one observation, not one per ping, and speckle
// cannot become certain by repetition (the paper's most confident cells were where its
// vehicle sat).
#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "core/geometry/pose.hpp"

namespace wl::sonar {

struct SonarOccupancyParams {
  double voxel_m = 0.08;
  double prob_hit = 0.7, prob_miss = 0.45;  // the sonar's own sensor model
  double clamp_min = 0.1192, clamp_max = 0.971;
  double interval_m = 0.10, interval_deg = 2.0;  // one update per voxel per pose interval
  double aperture_deg = 1.0;                     // elevation aperture: the footprint's width
  void validate() const;                         // UsageError naming the first bad value
};

// One beam of one ping, sonar frame: its bearing and either the range of its first
// accepted return (hit) or only the range it saw free water to.
struct BeamObservation {
  double bearing_rad = 0;
  double range_m = 0;
  bool hit = false;
};

struct SonarOccupancyStats {
  std::uint64_t pings = 0, beams_hit = 0, beams_free = 0, intervals = 0;
  std::uint64_t occupied_updates = 0, free_updates = 0, sub_rays = 0;
};
nlohmann::json toJson(const SonarOccupancyStats& s);

class SonarOccupancy {
 public:
  explicit SonarOccupancy(const SonarOccupancyParams& p);
  void insertPing(const Pose& T_map_sonar, const std::vector<BeamObservation>& beams);
  // Applies the open interval; call once after the last ping (tree() does not).
  void flush();
  octomap::OcTree& tree() { return *tree_; }
  std::unique_ptr<octomap::OcTree> releaseTree();
  const SonarOccupancyStats& stats() const { return stats_; }

 private:
  void addRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& end, bool hit);
  SonarOccupancyParams p_;
  std::unique_ptr<octomap::OcTree> tree_;
  octomap::KeySet occupied_, free_;
  octomap::KeyRay ray_;
  std::optional<Pose> interval_start_;
  SonarOccupancyStats stats_;
};

}  // namespace wl::sonar
