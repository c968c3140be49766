#pragma once
// Where a sonar detection is (docs/sonar.md "Geometry"): polar to Cartesian in the sonar
// frame (seed paper Eqs. 2-4), the sound-speed correction of range, the sonar-to-LiDAR
// transform (Eq. 5), and the pose of each ping at its own time, interpolated on SE(3)
// between the registered scans around it (the paper takes the last scan's pose,
// Algorithm 3 line 9; both are offered so the difference can be measured).
#include <Eigen/Core>
#include <optional>

#include "core/geometry/pose.hpp"
#include "core/sonar/ping.hpp"

namespace wl::sonar {

// Eqs. (2)-(4) with the elevation angle theta: the fan lies in the sonar x-z plane, the
// beam's bearing phi from x toward z, theta across the fan (toward y). The point the
// method keeps is the arc's centre, theta = 0.
Eigen::Vector3d polarToSonar(double range_m, double bearing_rad, double theta_rad = 0);

// Range of a (sub-)bin, corrected for the true sound speed (0: the one the sonar assumed).
double detectionRange(const Ping& ping, double bin, double true_sound_speed_mps);

// The geodesic between two poses: a * exp(s * log(a^-1 b)), s in [0, 1].
Pose interpolateSE3(const Pose& a, const Pose& b, double s);

enum class PingPoseRule { Interpolate, LastScan };

// Looks up the sonar's pose at a ping time in a trajectory of LiDAR poses (map frame,
// sorted by time): T_map_sonar = T_map_lidar(t + clock_offset) * T_lidar_sonar.
class PingPoser {
 public:
  // max_gap_s: a ping whose neighbouring scans are further apart than this gets no pose.
  PingPoser(const Trajectory& lidar_in_map, const Pose& sonar_to_lidar, PingPoseRule rule,
            double clock_offset_s, double max_gap_s);
  // nullopt: no registered scan on both sides of the ping within max_gap (never
  // extrapolated). With LastScan: the last scan at or before the ping, within max_gap.
  std::optional<Pose> sonarInMap(double ping_t) const;
  // The LiDAR pose alone (same rule), for callers that re-project with new extrinsics.
  std::optional<Pose> lidarInMap(double ping_t) const;

 private:
  const Trajectory& trajectory_;
  Pose sonar_to_lidar_;
  PingPoseRule rule_;
  double clock_offset_s_, max_gap_s_;
};

// The water surface seen from the sonar: the vehicle floats, so the surface is, to first
// order, a fixed plane in the sonar frame: up (unit, sonar frame) and the sonar's depth
// below it. A beam pointing up leaves the water at range depth / (u . up); an echo beyond
// that range can only have come back by way of the surface (a multipath ghost), and one
// at it is the surface itself or above it.
struct WaterPlane {
  Eigen::Vector3d up_sonar = Eigen::Vector3d::Zero();  // zero: no water plane known
  double depth_m = 0;
  double margin_m = 0.05;  // echoes within this of the surface range count as the surface
  bool known() const { return up_sonar.squaredNorm() > 0.5; }
  // Range at which the unit sonar-frame direction u reaches the surface; +inf if never.
  double surfaceRange(const Eigen::Vector3d& u) const;
};

enum class Rejection { None, AboveWater, SurfaceGhost };
// AboveWater: at the surface range or above the plane (within margin); SurfaceGhost:
// beyond the surface range by more than the margin.
Rejection classifyDetection(const WaterPlane& w, const Eigen::Vector3d& u, double range_m);

}  // namespace wl::sonar
