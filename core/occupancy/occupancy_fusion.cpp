#include "core/occupancy/occupancy_fusion.hpp"

#include <octomap/OcTree.h>

#include <chrono>
#include <cmath>
#include <string>

#include "core/common/error.hpp"
#include "core/common/stopwatch.hpp"
#include "core/occupancy/batch_update.hpp"
#include "core/occupancy/scan_keys.hpp"

namespace wl {

namespace {

void checkSpans(const PointCloud& dense, const std::vector<ScanSpan>& scans) {
  for (std::size_t i = 0; i < scans.size(); ++i) {
    if (scans[i].begin > dense.size() || scans[i].count > dense.size() - scans[i].begin)
      throw UsageError("occupancy: scan " + std::to_string(i) + " spans points [" +
                       std::to_string(scans[i].begin) + ", " +
                       std::to_string(scans[i].begin + scans[i].count) + ") of a cloud of " +
                       std::to_string(dense.size()));
    if (!scans[i].origin_m.allFinite())
      throw UsageError("occupancy: scan " + std::to_string(i) + " has a non-finite origin");
  }
}

}  // namespace

OccupancyFusion::OccupancyFusion(const OccupancyParams& params)
    : params_(params),
      tree_(makeOcTree(params)),
      keys_(std::make_unique<occupancy_detail::ScanKeyComputer>(*tree_)) {}

OccupancyFusion::~OccupancyFusion() = default;
OccupancyFusion::OccupancyFusion(OccupancyFusion&&) noexcept = default;
OccupancyFusion& OccupancyFusion::operator=(OccupancyFusion&&) noexcept = default;

void OccupancyFusion::insertScan(const PointCloud& points_in_map, const Eigen::Vector3d& origin_m,
                                 Progress& progress) {
  insertScan(std::span<const Eigen::Vector3f>(points_in_map.points), origin_m, progress);
}

void OccupancyFusion::insertScan(std::span<const Eigen::Vector3f> points,
                                 const Eigen::Vector3d& origin_m, Progress& progress) {
  if (!tree_) throw UsageError("occupancy: insertScan after releaseTree");
  if (!origin_m.allFinite()) throw UsageError("occupancy: non-finite scan origin");
  auto t0 = std::chrono::steady_clock::now();
  // OctoMap's point3d is float: the origin is rounded exactly as insertPointCloud's
  // caller would round it.
  const occupancy_detail::ScanKeys keys =
      keys_->compute(points, origin_m.cast<float>(), params_.octomapMaxRange(), progress,
                     {.guard = params_.grazing_clearance_voxels > 0 ? guard_ : nullptr,
                      .clearance_m = params_.grazing_clearance_voxels * params_.voxel_size_m,
                      .max_cos = std::sin(params_.grazing_angle_deg * M_PI / 180.0)});
  stats_.keys_s += secondsSince(t0);
  progress.checkCancelled();  // last chance: nothing of this scan is in the tree yet

  t0 = std::chrono::steady_clock::now();
  // insertPointCloud: "insert data into tree": free cells (miss) first, then occupied.
  occupancy_detail::applyUpdates(*tree_, keys.free_codes, tree_->getProbMissLog());
  occupancy_detail::applyUpdates(*tree_, keys.occupied_codes, tree_->getProbHitLog());
  stats_.update_s += secondsSince(t0);

  ++stats_.scans;
  stats_.rays += keys.rays;
  stats_.clipped_rays += keys.clipped_rays;
  stats_.out_of_map += keys.out_of_map;
  stats_.ray_voxels += keys.ray_voxels;
  stats_.free_updates += keys.free_codes.size();
  stats_.occupied_updates += keys.occupied_codes.size();
  stats_.spared_voxels += keys.spared_voxels;
}

std::unique_ptr<octomap::OcTree> OccupancyFusion::releaseTree() {
  keys_.reset();
  return std::move(tree_);
}

OccupancyResult fuseOccupancy(const PointCloud& dense, const std::vector<ScanSpan>& scans,
                              const OccupancyParams& params, Progress& progress) {
  checkSpans(dense, scans);
  std::uint64_t total = 0;
  for (const ScanSpan& s : scans) total += s.count;
  OccupancyFusion fusion(params);
  std::uint64_t done = 0;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const ScanSpan& s = scans[i];
    // Per-scan progress mapped into the whole run.
    Progress scan_progress([&](const std::string&, double fraction, const std::string&) {
      if (fraction < 0) return;  // a message, not a fraction
      progress.update(done + static_cast<std::uint64_t>(fraction * s.count), total,
                      "scan " + std::to_string(i + 1) + "/" + std::to_string(scans.size()));
    });
    fusion.insertScan(std::span<const Eigen::Vector3f>(dense.points).subspan(s.begin, s.count),
                      s.origin_m, scan_progress);
    done += s.count;
    progress.update(done, total);
  }
  OccupancyResult result;
  result.stats = fusion.stats();
  result.tree = fusion.releaseTree();
  return result;
}

std::unique_ptr<octomap::OcTree> fuseOccupancyWithOctomap(const PointCloud& dense,
                                                          const std::vector<ScanSpan>& scans,
                                                          const OccupancyParams& params) {
  checkSpans(dense, scans);
  auto tree = makeOcTree(params);
  for (const ScanSpan& s : scans) {
    octomap::Pointcloud cloud;
    cloud.reserve(s.count);
    for (std::size_t i = s.begin; i < s.begin + s.count; ++i) {
      const Eigen::Vector3f& p = dense.points[i];
      cloud.push_back(p.x(), p.y(), p.z());
    }
    const Eigen::Vector3f o = s.origin_m.cast<float>();
    tree->insertPointCloud(cloud, octomap::point3d(o.x(), o.y(), o.z()), params.octomapMaxRange(),
                           /*lazy_eval=*/false, /*discretize=*/false);
  }
  return tree;
}

nlohmann::json toJson(const OccupancyFusionStats& s) {
  return {{"scans", s.scans},
          {"rays", s.rays},
          {"clipped_rays", s.clipped_rays},
          {"out_of_map", s.out_of_map},
          {"ray_voxels", s.ray_voxels},
          {"free_updates", s.free_updates},
          {"occupied_updates", s.occupied_updates},
          {"spared_voxels", s.spared_voxels},
          {"keys_s", s.keys_s},
          {"update_s", s.update_s}};
}

}  // namespace wl
