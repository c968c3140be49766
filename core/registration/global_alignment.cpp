#include "core/registration/global_alignment.hpp"

#include <pcl/features/fpfh.h>
#include <pcl/features/normal_3d.h>
#include <pcl/point_types.h>
#include <pcl/registration/sample_consensus_prerejective.h>
#include <pcl/search/kdtree.h>

#include <cstdlib>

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
  ne.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  ne.setRadiusSearch(radius_m);
  ne.setViewPoint(static_cast<float>(viewpoint.x()), static_cast<float>(viewpoint.y()),
                  static_cast<float>(viewpoint.z()));
  pcl::PointCloud<pcl::Normal> normals;
  ne.compute(normals);
  CloudN::Ptr out(new CloudN);
  out->reserve(xyz->size());
  for (std::size_t i = 0; i < xyz->size(); ++i) {
    const pcl::Normal& n = normals[i];
    if (!std::isfinite(n.normal_x) || !std::isfinite(n.normal_y) || !std::isfinite(n.normal_z)) continue;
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
  const CloudN::Ptr src = withNormals(source, p.feature_cell_m, p.normal_radius_m, Eigen::Vector3d::Zero());
  const CloudN::Ptr tgt = withNormals(target, p.feature_cell_m, p.normal_radius_m, target_viewpoint);
  out.source_points = src->size();
  out.target_points = tgt->size();
  constexpr std::size_t kMinPoints = 30;
  if (src->size() < kMinPoints || tgt->size() < kMinPoints) return out;
  const Features::Ptr fs = fpfh(src, p.feature_radius_m);
  const Features::Ptr ft = fpfh(tgt, p.feature_radius_m);
  // Implausible candidates (outside the region the vehicle can have reached) are retried
  // with another sample sequence, at most this many times.
  constexpr int kAttempts = 4;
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
    if (plausible && ((T.translation() - plausible->centre).norm() > plausible->max_distance_m ||
                      rotationAngleDeg(plausible->rotation.transpose() * T.linear()) > plausible->max_rotation_deg))
      continue;
    out.found = true;
    out.transform = T;
    out.inlier_fraction = static_cast<double>(sac.getInliers().size()) / static_cast<double>(src->size());
    return out;
  }
  return out;
}

}  // namespace wl
