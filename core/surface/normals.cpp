#include "core/surface/normals.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <atomic>
#include <chrono>
#include <mutex>

#include "core/common/error.hpp"
#include "core/spatial/kd_tree.hpp"

namespace wl {
namespace {

template <class OriginOf>
void orientWith(PointCloud& cloud, OriginOf&& origin_of) {
  if (cloud.normals.size() != cloud.size())
    throw UsageError("orientNormalsToward: cloud has no normals");
  tbb::parallel_for(std::size_t(0), cloud.size(), [&](std::size_t i) {
    const Eigen::Vector3d to_origin = origin_of(i) - cloud.points[i].cast<double>();
    if (to_origin.dot(cloud.normals[i].cast<double>()) < 0) cloud.normals[i] = -cloud.normals[i];
  });
}

}  // namespace

NormalResult estimateNormals(PointCloud& cloud, const NormalParams& params, Progress& progress) {
  if (params.k_neighbours < 3) throw UsageError("estimateNormals: k_neighbours must be at least 3");
  const auto t0 = std::chrono::steady_clock::now();
  NormalResult result;
  const std::size_t n = cloud.size();
  cloud.normals.assign(n, Eigen::Vector3f::UnitZ());
  if (n == 0) return result;
  const KdTree3f tree(cloud.points);
  const std::size_t k = std::min<std::size_t>(std::size_t(params.k_neighbours), n);

  std::atomic<std::size_t> done{0}, degenerate{0};
  std::mutex progress_mutex;
  struct Scratch {
    std::vector<std::uint32_t> idx;
    std::vector<float> d2;
  };
  tbb::enumerable_thread_specific<Scratch> scratch;
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, n, 4096), [&](const tbb::blocked_range<std::size_t>& r) {
        progress.checkCancelled();  // every worker, not only the one reporting below
        Scratch& s = scratch.local();
        s.idx.resize(k);
        s.d2.resize(k);
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          const auto found =
              std::size_t(tree.knn(cloud.points[i], int(k), s.idx.data(), s.d2.data()));
          Eigen::Vector3d mean = Eigen::Vector3d::Zero();
          for (std::size_t j = 0; j < found; ++j) mean += cloud.points[s.idx[j]].cast<double>();
          mean /= double(std::max<std::size_t>(found, 1));
          Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
          for (std::size_t j = 0; j < found; ++j) {
            const Eigen::Vector3d d = cloud.points[s.idx[j]].cast<double>() - mean;
            cov.noalias() += d * d.transpose();
          }
          Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
          eig.computeDirect(cov);
          // Degenerate: fewer than 3 points, or all neighbours on a line (second eigenvalue 0).
          if (found < 3 || !(eig.eigenvalues()(1) > 1e-18 * std::max(1.0, eig.eigenvalues()(2)))) {
            ++degenerate;
            continue;
          }
          cloud.normals[i] = eig.eigenvectors().col(0).normalized().cast<float>();
        }
        const std::size_t now = done += r.size();
        if (progress_mutex.try_lock()) {
          std::lock_guard lock(progress_mutex, std::adopt_lock);
          progress.update(now, n, "normals");
        }
      });
  result.degenerate = degenerate;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

void orientNormalsToward(PointCloud& cloud, const Eigen::Vector3d& viewpoint) {
  orientWith(cloud, [&](std::size_t) { return viewpoint; });
}

void orientNormalsToward(PointCloud& cloud, const std::vector<Eigen::Vector3d>& origins,
                         const std::vector<std::uint32_t>& origin_index) {
  if (origin_index.size() != cloud.size())
    throw UsageError("orientNormalsToward: one origin index per point is required");
  for (std::uint32_t o : origin_index)
    if (o >= origins.size()) throw UsageError("orientNormalsToward: origin index out of range");
  orientWith(cloud, [&](std::size_t i) { return origins[origin_index[i]]; });
}

void orientNormalsToward(PointCloud& cloud, const std::vector<Eigen::Vector3f>& per_point_origin) {
  if (per_point_origin.size() != cloud.size())
    throw UsageError("orientNormalsToward: one origin per point is required");
  orientWith(cloud, [&](std::size_t i) { return per_point_origin[i].cast<double>(); });
}

}  // namespace wl
