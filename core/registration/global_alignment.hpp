#pragma once
// Global alignment of a scan to a map without an initial guess: FPFH features (Rusu et
// al. 2009) on both clouds sub-sampled at feature_cell_m, matched by PCL's
// SampleConsensusPrerejective (Buch et al. 2013: 3-point samples, rejected early by edge-
// length similarity, scored by the inlier share). The relocalisation of a lost track.
#include <cstdint>
#include <optional>

#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"

namespace wl {

struct GlobalAlignmentParams {
  double feature_cell_m = 0.4;     // both clouds sub-sampled at this cell
  double normal_radius_m = 1.0;    // PCA normals within this radius
  double feature_radius_m = 2.0;   // FPFH support radius
  int max_iterations = 30000;      // RANSAC samples
  double inlier_distance_m = 0.6;  // a transformed source point within this is an inlier
  double min_inlier_fraction = 0.3;
  double similarity = 0.9;            // edge-length similarity of the prerejection
  int correspondence_randomness = 5;  // each sample draws among this many nearest features
  std::uint32_t seed = 1;             // PCL draws with std::rand: seeded for repeatable runs
};

struct GlobalAlignmentResult {
  bool found = false;
  Pose transform = Pose::Identity();  // source -> target
  double inlier_fraction = 0;
  std::size_t source_points = 0, target_points = 0;
};

// Registers source (its own frame) into target. target_viewpoint orients the target's
// normals (e.g. the last sensor position); the source's face its own origin. When
// plausible is given, a candidate whose translation lies farther than max_distance_m from
// centre, or whose rotation differs from rotation by more than max_rotation_deg, is
// refused, and of the plausible candidates of several consensus runs that fit about as
// well as the best, the one turned least from rotation is taken (the vehicle cannot have
// got there; a symmetric platform otherwise matches turned by 90 or 180 degrees).
struct PlausibleRegion {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double max_distance_m = 0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  double max_rotation_deg = 180.0;
};
GlobalAlignmentResult alignGlobally(const PointCloud& source, const PointCloud& target,
                                    const Eigen::Vector3d& target_viewpoint,
                                    const GlobalAlignmentParams& p,
                                    const std::optional<PlausibleRegion>& plausible = std::nullopt);

}  // namespace wl
