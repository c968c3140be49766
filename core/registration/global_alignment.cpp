#include "core/registration/global_alignment.hpp"

#include <pcl/features/fpfh.h>
#include <pcl/features/normal_3d.h>
#include <pcl/point_types.h>
#include <pcl/registration/sample_consensus_prerejective.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "core/registration/voxel_grid.hpp"

namespace wl {
namespace {

using PointN = pcl::PointNormal;
using CloudN = pcl::PointCloud<PointN>;
using Features = pcl::PointCloud<pcl::FPFHSignature33>;

// Sub-sampled cloud with PCA normals oriented towards viewpoint; points whose normal is
// undefined (too few neighbours) are dropped.
CloudN::Ptr withNormals(const PointCloud& in, double cell_m, double radius_m,
                        const Eigen::Vector3d& viewpoint) {
  const PointCloud s = voxelDownsample(in, cell_m);
  pcl::PointCloud<pcl::PointXYZ>::Ptr xyz(new pcl::PointCloud<pcl::PointXYZ>);
  xyz->reserve(s.size());
  for (const auto& p : s.points) xyz->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(xyz);
  ne.setSearchMethod(
      pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  ne.setRadiusSearch(radius_m);
  ne.setViewPoint(static_cast<float>(viewpoint.x()), static_cast<float>(viewpoint.y()),
                  static_cast<float>(viewpoint.z()));
  pcl::PointCloud<pcl::Normal> normals;
  ne.compute(normals);
  CloudN::Ptr out(new CloudN);
  out->reserve(xyz->size());
  for (std::size_t i = 0; i < xyz->size(); ++i) {
    const pcl::Normal& n = normals[i];
    if (!std::isfinite(n.normal_x) || !std::isfinite(n.normal_y) || !std::isfinite(n.normal_z))
      continue;
    PointN q;
    q.x = (*xyz)[i].x;
    q.y = (*xyz)[i].y;
    q.z = (*xyz)[i].z;
    q.normal_x = n.normal_x;
    q.normal_y = n.normal_y;
    q.normal_z = n.normal_z;
    q.curvature = n.curvature;
    out->push_back(q);
  }
  return out;
}

Features::Ptr fpfh(const CloudN::Ptr& cloud, double radius_m) {
  pcl::FPFHEstimation<PointN, PointN, pcl::FPFHSignature33> fe;
  fe.setInputCloud(cloud);
  fe.setInputNormals(cloud);
  fe.setSearchMethod(pcl::search::KdTree<PointN>::Ptr(new pcl::search::KdTree<PointN>));
  fe.setRadiusSearch(radius_m);
  Features::Ptr f(new Features);
  fe.compute(*f);
  return f;
}

}  // namespace

GlobalAlignmentResult alignGlobally(const PointCloud& source, const PointCloud& target,
                                    const Eigen::Vector3d& target_viewpoint,
                                    const GlobalAlignmentParams& p,
                                    const std::optional<PlausibleRegion>& plausible) {
  GlobalAlignmentResult out;
  if (source.empty() || target.empty()) return out;
  const CloudN::Ptr src =
      withNormals(source, p.feature_cell_m, p.normal_radius_m, Eigen::Vector3d::Zero());
  const CloudN::Ptr tgt =
      withNormals(target, p.feature_cell_m, p.normal_radius_m, target_viewpoint);
  out.source_points = src->size();
  out.target_points = tgt->size();
  constexpr std::size_t kMinPoints = 30;
  if (src->size() < kMinPoints || tgt->size() < kMinPoints) return out;
  const Features::Ptr fs = fpfh(src, p.feature_radius_m);
  const Features::Ptr ft = fpfh(tgt, p.feature_radius_m);
  // Several consensus runs, each from its own sample sequence. Without a plausible region
  // the first one found is taken. With one, implausible candidates (outside the region the
  // vehicle can have reached) are dropped, and among those whose inlier share is close to
  // the best one's, the one turned least from the region's rotation wins: a symmetric
  // structure (a square platform, a pontoon) matches about as well turned by 90 or 180
  // degrees, and the vehicle is far likelier to have kept its heading than to have turned
  // by a symmetry angle while it was lost.
  constexpr int kAttempts = 4;
  constexpr double kCloseInlierShare = 0.85;
  struct Candidate {
    Pose T;
    double inliers;
    double turn_deg;
  };
  std::vector<Candidate> found;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    pcl::SampleConsensusPrerejective<PointN, PointN, pcl::FPFHSignature33> sac;
    sac.setInputSource(src);
    sac.setSourceFeatures(fs);
    sac.setInputTarget(tgt);
    sac.setTargetFeatures(ft);
    sac.setMaximumIterations(p.max_iterations);
    sac.setNumberOfSamples(3);
    sac.setCorrespondenceRandomness(p.correspondence_randomness);
    sac.setSimilarityThreshold(static_cast<float>(p.similarity));
    sac.setMaxCorrespondenceDistance(p.inlier_distance_m);
    sac.setInlierFraction(static_cast<float>(p.min_inlier_fraction));
    std::srand(p.seed + static_cast<std::uint32_t>(attempt) * 7919u);
    CloudN aligned;
    sac.align(aligned);
    if (!sac.hasConverged()) continue;
    Pose T = Pose::Identity();
    T.matrix() = sac.getFinalTransformation().cast<double>();
    const double inliers =
        static_cast<double>(sac.getInliers().size()) / static_cast<double>(src->size());
    if (!plausible) {
      found.push_back({T, inliers, 0.0});
      break;
    }
    const double turn = rotationAngleDeg(plausible->rotation.transpose() * T.linear());
    if ((T.translation() - plausible->centre).norm() > plausible->max_distance_m ||
        turn > plausible->max_rotation_deg)
      continue;
    found.push_back({T, inliers, turn});
  }
  if (found.empty()) return out;
  double best_inliers = 0;
  for (const Candidate& c : found) best_inliers = std::max(best_inliers, c.inliers);
  const Candidate* pick = nullptr;
  for (const Candidate& c : found)
    if (c.inliers >= kCloseInlierShare * best_inliers && (!pick || c.turn_deg < pick->turn_deg))
      pick = &c;
  out.found = true;
  out.transform = pick->T;
  out.inlier_fraction = pick->inliers;
  return out;
}

}  // namespace wl
