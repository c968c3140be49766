#pragma once
// Accuracy and completeness of a reconstruction against the truth mesh (docs/metrics.md):
//  - accuracy: distance from every reconstruction sample (points of a cloud, or uniform
//    samples of a mesh) to the nearest truth triangle; mean and 95th percentile;
//  - completeness: share of the truth structure's surface (uniform samples) whose
//    nearest reconstruction sample is within threshold_m (0.10 m, docs/contract.md);
//  - optionally, the share of it the sensors observed and completeness over that share.
// Both are split above / below the waterline by the truth faces' `submerged` flag:
// accuracy by the nearest truth face, completeness by the face the truth sample lies on.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/common/progress.hpp"
#include "core/geometry/mesh.hpp"

namespace wl {

class PointNeighbours;

struct SurfaceMetricsParams {
  double completeness_threshold_m = 0.10;
  // Truth surface samples for completeness: one per truth_spacing_m^2. Only the
  // statistics depend on it (each sample is a Bernoulli trial), not the expected value.
  double truth_spacing_m = 0.05;
};

struct SurfaceStats {
  std::size_t accuracy_samples = 0;
  std::optional<double> accuracy_mean_m;  // empty when no sample was measured
  std::optional<double> accuracy_p95_m;
  std::size_t completeness_samples = 0;
  std::optional<double> completeness_pct;  // empty when the truth has no such surface
  double truth_area_m2 = 0;
  // With the observed truth surface (truth/observed.ply): truth samples within
  // threshold_m of an observed point, and those of them also within threshold_m of the
  // reconstruction. Both percentages are empty without observed points (or samples).
  std::size_t observed_samples = 0, observed_complete_samples = 0;
  std::optional<double> observed_pct;               // 100 observed / completeness_samples
  std::optional<double> completeness_observed_pct;  // 100 observed_complete / observed
};

struct SurfaceMetrics {
  SurfaceStats all, above, below;
  std::size_t excluded_reconstruction_samples = 0;  // nearest truth face not structure
  std::size_t excluded_truth_faces = 0;             // e.g. the sea bed
  // Per reconstruction sample, where its nearest truth face is: kNotMeasured (sea bed,
  // or no truth face), kAbove or kBelow the waterline.
  enum SamplePart : std::uint8_t { kNotMeasured = 0, kAbove = 1, kBelow = 2 };
  std::vector<std::uint8_t> reconstruction_part;
};

// reconstruction: samples already in the truth frame. structure_faces: empty = every
// truth face is structure; else faces with 0 (e.g. the sea bed) are left out of
// completeness, and reconstruction samples nearest to them are left out of accuracy.
SurfaceMetrics computeSurfaceMetrics(const std::vector<Eigen::Vector3f>& reconstruction,
                                     const TriangleMesh& truth,
                                     const std::vector<std::uint8_t>& structure_faces,
                                     const SurfaceMetricsParams& p, Progress& progress);
// The same, plus the observed-surface figures when `observed` (points in the truth
// frame, e.g. truth/observed.ply) is given; nullptr leaves them empty.
SurfaceMetrics computeSurfaceMetrics(const std::vector<Eigen::Vector3f>& reconstruction,
                                     const TriangleMesh& truth,
                                     const std::vector<std::uint8_t>& structure_faces,
                                     const std::vector<Eigen::Vector3f>* observed,
                                     const SurfaceMetricsParams& p, Progress& progress);
// The same with the observed points' search structure built by the caller (evaluate also
// measures the observed share of the truth samples behind the characteristic lengths).
SurfaceMetrics computeSurfaceMetrics(const std::vector<Eigen::Vector3f>& reconstruction,
                                     const TriangleMesh& truth,
                                     const std::vector<std::uint8_t>& structure_faces,
                                     const PointNeighbours* observed, const SurfaceMetricsParams& p,
                                     Progress& progress);

// Linear-interpolation percentile (Hyndman & Fan type 7, numpy's default) of v, q in [0, 100].
double percentile(std::vector<float> v, double q);

}  // namespace wl
