#include "core/surface/mesher_input.hpp"

#include <limits>
#include <unordered_set>

#include "core/occupancy/octree_key.hpp"
#include "core/occupancy/voxel_components.hpp"

namespace wl {
namespace {

// The trajectory position nearest to p (the orientation fallback).
Eigen::Vector3d nearestOrigin(const Trajectory& trajectory, const Eigen::Vector3f& p) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  for (const auto& s : trajectory) {
    const double d = (s.pose.translation() - p.cast<double>()).squaredNorm();
    if (d < best) {
      best = d;
      o = s.pose.translation();
    }
  }
  return o;
}

}  // namespace

nlohmann::json toJson(const MesherInputStats& s) {
  return {{"degenerate_normals", s.degenerate_normals},
          {"orientation_fallbacks", s.orientation_fallbacks},
          {"occupied_voxels", s.occupied_voxels},
          {"unhit_voxels_dropped", s.unhit_voxels},
          {"small_cluster_voxels_dropped", s.small_cluster_voxels},
          {"filtered_dense_points", s.filtered_points},
          {"thinning_cell_m", s.thinning_cell_m}};
}

SurfaceVoxels surfaceVoxels(std::span<const Eigen::Vector3f> occupied_centres,
                            const ViewDirections& dirs, const SurfaceVoxelParams& params,
                            MesherInputStats& stats, const Progress& progress) {
  const OcTreeKeys keys(params.voxel_m);
  stats.occupied_voxels = occupied_centres.size();
  SurfaceVoxels hit;
  hit.centres.reserve(occupied_centres.size());
  hit.keys.reserve(occupied_centres.size());
  progress.checkCancelled();
  for (const auto& c : occupied_centres) {
    std::uint64_t k = 0;
    if (!keys.key(c, k) || !dirs.count(k)) {
      ++stats.unhit_voxels;
      continue;
    }
    hit.centres.push_back(c);
    hit.keys.push_back(k);
  }
  std::vector<char> keep;
  stats.small_cluster_voxels = keepLargeComponents(hit.keys, params.min_cluster_voxels,
                                                   params.cluster_reach_voxels, keep, progress);
  if (stats.small_cluster_voxels == 0) return hit;
  SurfaceVoxels out;
  for (std::size_t i = 0; i < keep.size(); ++i)
    if (keep[i]) {
      out.centres.push_back(hit.centres[i]);
      out.keys.push_back(hit.keys[i]);
    }
  return out;
}

MesherInput occupiedVoxelInput(const SurfaceVoxels& surface, const ViewDirections& dirs,
                               const Trajectory& poses, const NormalParams& normals,
                               const MesherInputStats& stats, Progress& progress) {
  MesherInput in;
  in.stats = stats;
  in.cloud.points = surface.centres;
  if (in.cloud.empty()) return in;
  in.stats.degenerate_normals = estimateNormals(in.cloud, normals, progress).degenerate;
  std::vector<Eigen::Vector3f> origin(in.cloud.size());
  for (std::size_t i = 0; i < in.cloud.size(); ++i) {
    const Eigen::Vector3f& c = in.cloud.points[i];
    auto it = dirs.find(surface.keys[i]);
    if (it != dirs.end() && it->second.squaredNorm() > 0) {
      origin[i] = c + it->second.normalized();
    } else {  // directions summing to zero (hits from opposite sides)
      origin[i] = nearestOrigin(poses, c).cast<float>();
      ++in.stats.orientation_fallbacks;
    }
  }
  orientNormalsToward(in.cloud, origin);
  return in;
}

struct FilteredDenseInput::Keys {
  Keys(const SurfaceVoxels& surface, double voxel_m)
      : of(voxel_m), surface(surface.keys.begin(), surface.keys.end()) {}
  OcTreeKeys of;
  std::unordered_set<std::uint64_t> surface;
};

FilteredDenseInput::FilteredDenseInput(const SurfaceVoxels& surface, double voxel_m,
                                       double thinning_cell_m, const MesherInputStats& stats)
    : keys_(std::make_unique<Keys>(surface, voxel_m)), thin_(thinning_cell_m), stats_(stats) {
  stats_.thinning_cell_m = thin_.cellSize();
}

FilteredDenseInput::~FilteredDenseInput() = default;

void FilteredDenseInput::add(std::span<const Eigen::Vector3f> points,
                             const Eigen::Vector3d& origin_m) {
  const Eigen::Vector3f origin = origin_m.cast<float>();
  std::uint64_t k = 0;
  for (const auto& p : points)
    if (keys_->of.key(p, k) && keys_->surface.count(k)) {
      ++stats_.filtered_points;
      thin_.add(p, (origin - p).normalized());
    }
}

MesherInput FilteredDenseInput::finish(const Trajectory& poses, const NormalParams& normals,
                                       Progress& progress) {
  MesherInput in;
  in.stats = stats_;
  CellThinning::Result cells = thin_.result();
  in.cloud.points = std::move(cells.points);
  if (in.cloud.empty()) return in;
  in.stats.degenerate_normals = estimateNormals(in.cloud, normals, progress).degenerate;
  std::vector<Eigen::Vector3f> origin(in.cloud.size());
  for (std::size_t i = 0; i < in.cloud.size(); ++i) {
    const Eigen::Vector3f& c = in.cloud.points[i];
    if (cells.view_dirs[i].squaredNorm() > 1e-12f) {
      origin[i] = c + cells.view_dirs[i].normalized();
    } else {  // seen from opposite sides in equal measure
      origin[i] = nearestOrigin(poses, c).cast<float>();
      ++in.stats.orientation_fallbacks;
    }
  }
  orientNormalsToward(in.cloud, origin);
  return in;
}

double denseThinningCell(double voxel_m, double smallest_ball_m) {
  double cell_m = 0.5 * voxel_m;
  if (smallest_ball_m > 0) cell_m = std::min(cell_m, 0.5 * smallest_ball_m);
  return cell_m;
}

}  // namespace wl
