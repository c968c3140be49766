#pragma once
// Attitude search: a coarse-to-fine grid over rotation offsets about the sensor's own axes
// (x, y: roll and pitch of the inverted LiDAR; z: yaw), at a fixed position, from each of
// several base hypotheses, scored by the truncated squared distance of a few hundred scan
// points to a target cloud. Waves roll and pitch a kayak by up to ~20 degrees between
// scans 1 s apart and it turns at up to 35 deg/s at a structure's ends: beyond the basin
// of a local ICP, so the coarse stage starts from this search's best candidate.
#include <vector>

#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"

namespace wl {

class IcpCloudTarget;

struct AttitudeSearchParams {
  double roll_pitch_deg = 15.0;    // offsets up to +-this about x and y (0: no search)
  double yaw_deg = 15.0;           // and up to +-this about z
  double step_deg = 5.0;           // grid step of the first level
  double radius_m = 1.0;           // the score's distances are truncated here
  std::size_t score_points = 150;  // points of the scan that are scored
};

struct AttitudeSearchResult {
  Pose pose = Pose::Identity();
  std::size_t base = 0;  // index of the base hypothesis the best grew from
  Eigen::Vector3d offset_deg = Eigen::Vector3d::Zero();  // best offset about x, y, z
  // The best offset lies on the first level's outer ring for roll/pitch or yaw: the true
  // attitude may lie beyond the searched range (a doubtful registration).
  bool at_edge = false;
  double score = 0;  // truncated squared distance sum of the best
  int candidates = 0;
};

// Levels: the whole range in steps of step_deg from every base, then the best and its 26
// neighbours at half and a quarter of the step. Scored on all cores with a shared
// early-exit bound; the result does not depend on thread timing (a candidate is dropped
// only once strictly above a score another reached; ties keep the first).
AttitudeSearchResult attitudeSearch(const IcpCloudTarget& target, const PointCloud& scan,
                                    const std::vector<Pose>& bases, const AttitudeSearchParams& p);

}  // namespace wl
