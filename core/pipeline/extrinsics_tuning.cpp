#include "core/pipeline/extrinsics_tuning.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace wl {

ExtrinsicsTuning::ExtrinsicsTuning(const std::filesystem::path& result_dir)
    : in_(std::make_unique<CalibrationInputs>(loadCalibrationInputs(result_dir))) {
  reprojector_ = std::make_unique<sonar::Reprojector>(in_->detections, in_->trajectory, in_->rule,
                                                      in_->max_gap_s);
  // The faces do not depend on the extrinsics; the vertical is the run's (upMap takes the
  // plane of the vehicle's path when there is one, which no extrinsic changes).
  index_ =
      std::make_unique<sonar::LidarSurfaceIndex>(in_->lidar_map, in_->upMap(in_->run_extrinsics));
}

ExtrinsicsTuning::~ExtrinsicsTuning() = default;

TuningScore ExtrinsicsTuning::evaluate(const sonar::Extrinsics& e,
                                       std::vector<Eigen::Vector3f>* points) {
  *points = reprojector_->project(e.pose(), e.clock_offset_s, &frames_);
  const std::vector<Eigen::Vector3f>& p = *points;
  // The same residual as LidarSurfaceIndex::score with the beams' elevation arcs: the
  // leading edge's distance to the nearest face, -1 with no face near, NaN without a pose.
  residuals_.resize(p.size());
  const double half = in_->aperture_deg * M_PI / 360;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, p.size(), 2048),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i < r.end(); ++i) {
                        if (!p[i].allFinite()) {
                          residuals_[i] = NAN;
                          continue;
                        }
                        const sonar::LidarSurfaceIndex::Plane* f = index_->nearest(p[i]);
                        std::optional<sonar::LeadingEdge> edge;
                        if (f)
                          edge = sonar::leadingEdgeResidual(*f, p[i], frames_.origin[i],
                                                            frames_.across[i], half);
                        residuals_[i] = edge ? static_cast<float>(std::abs(edge->residual)) : -1.0f;
                      }
                    });
  const double cap = index_->capM();
  TuningScore s;
  std::vector<float> matched;
  matched.reserve(p.size());
  double sq = 0;
  std::uint64_t inliers = 0;
  for (const float r : residuals_) {
    if (std::isnan(r)) continue;
    ++s.points;
    if (r < 0) continue;
    const double c = std::min<double>(r, cap);
    inliers += r < cap;
    sq += c * c;
    matched.push_back(static_cast<float>(c));
  }
  s.matched = matched.size();
  if (!matched.empty()) {
    s.rms_m = std::sqrt(sq / static_cast<double>(s.matched));
    s.inlier_fraction = static_cast<double>(inliers) / static_cast<double>(s.matched);
    const auto mid = matched.begin() + static_cast<std::ptrdiff_t>(matched.size() / 2);
    std::nth_element(matched.begin(), mid, matched.end());
    s.median_m = *mid;
  }
  return s;
}

}  // namespace wl
