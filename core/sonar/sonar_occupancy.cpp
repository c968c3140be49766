#include "core/sonar/sonar_occupancy.hpp"

#include <cmath>
#include <string>

#include "core/common/error.hpp"
#include "core/sonar/geometry.hpp"

namespace wl::sonar {

void SonarOccupancyParams::validate() const {
  const auto fail = [](const std::string& what) { throw UsageError("sonar occupancy: " + what); };
  if (!(voxel_m > 0.001 && voxel_m < 10)) fail("voxel size must be in (0.001, 10) m");
  if (!(prob_hit > 0.5 && prob_hit < 1)) fail("hit probability must be in (0.5, 1)");
  if (!(prob_miss > 0 && prob_miss < 0.5)) fail("miss probability must be in (0, 0.5)");
  if (!(clamp_min > 0 && clamp_min < clamp_max && clamp_max < 1))
    fail("clamping must satisfy 0 < min < max < 1");
  if (!(interval_m >= 0) || !(interval_deg >= 0)) fail("the pose interval must not be negative");
  if (!(aperture_deg >= 0 && aperture_deg < 90)) fail("the aperture must be in [0, 90) degrees");
}

nlohmann::json toJson(const SonarOccupancyStats& s) {
  return {{"pings", s.pings},
          {"beams_hit", s.beams_hit},
          {"beams_free", s.beams_free},
          {"pose_intervals", s.intervals},
          {"occupied_updates", s.occupied_updates},
          {"free_updates", s.free_updates},
          {"sub_rays", s.sub_rays}};
}

SonarOccupancy::SonarOccupancy(const SonarOccupancyParams& p) : p_(p) {
  p_.validate();
  tree_ = std::make_unique<octomap::OcTree>(p_.voxel_m);
  tree_->setProbHit(p_.prob_hit);
  tree_->setProbMiss(p_.prob_miss);
  tree_->setClampingThresMin(p_.clamp_min);
  tree_->setClampingThresMax(p_.clamp_max);
}

void SonarOccupancy::addRay(const Eigen::Vector3d& o, const Eigen::Vector3d& e, bool hit) {
  ++stats_.sub_rays;
  const octomap::point3d a(float(o.x()), float(o.y()), float(o.z()));
  const octomap::point3d b(float(e.x()), float(e.y()), float(e.z()));
  if (tree_->computeRayKeys(a, b, ray_)) free_.insert(ray_.begin(), ray_.end());
  if (!hit) {
    octomap::OcTreeKey k;
    if (tree_->coordToKeyChecked(b, k)) free_.insert(k);  // the ray's last voxel is seen free
    return;
  }
  octomap::OcTreeKey k;
  if (tree_->coordToKeyChecked(b, k)) occupied_.insert(k);
}

void SonarOccupancy::insertPing(const Pose& T, const std::vector<BeamObservation>& beams) {
  if (interval_start_) {
    const Pose d = interval_start_->inverse() * T;
    if (d.translation().norm() > p_.interval_m || rotationAngleDeg(d.linear()) > p_.interval_deg)
      flush();
  }
  if (!interval_start_) interval_start_ = T;
  ++stats_.pings;
  const Eigen::Vector3d origin = T.translation();
  const double aperture = p_.aperture_deg * M_PI / 180;
  for (const BeamObservation& b : beams) {
    (b.hit ? stats_.beams_hit : stats_.beams_free)++;
    if (!(b.range_m > 0)) continue;
    // Sub-rays across the elevation aperture, one per voxel of the footprint's width.
    const int n = std::max(1, static_cast<int>(std::ceil(b.range_m * aperture / p_.voxel_m)));
    for (int i = 0; i < n; ++i) {
      const double theta = n == 1 ? 0.0 : aperture * ((i + 0.5) / n - 0.5);
      addRay(origin, T * polarToSonar(b.range_m, b.bearing_rad, theta), b.hit);
    }
  }
}

void SonarOccupancy::flush() {
  if (!interval_start_) return;
  for (const octomap::OcTreeKey& k : occupied_) {
    tree_->updateNode(k, true, true);
    ++stats_.occupied_updates;
  }
  for (const octomap::OcTreeKey& k : free_) {
    if (occupied_.count(k)) continue;
    tree_->updateNode(k, false, true);
    ++stats_.free_updates;
  }
  occupied_.clear();
  free_.clear();
  interval_start_.reset();
  ++stats_.intervals;
}

std::unique_ptr<octomap::OcTree> SonarOccupancy::releaseTree() {
  flush();
  tree_->updateInnerOccupancy();
  return std::move(tree_);
}

}  // namespace wl::sonar
