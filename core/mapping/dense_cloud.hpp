#pragma once
// Algorithm 2 of the seed paper, lines 6-7: every used scan's raw points projected with
// its registered pose, DenseMergedData = T P[i] U DenseMergedData, streamed to a PLY file
// scan by scan (never the whole dense cloud in memory).
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/common/progress.hpp"
#include "core/geometry/pose.hpp"
#include "core/io/scan_sequence.hpp"

namespace wl {

struct DenseCloudResult {
  std::uint64_t points = 0;
  std::size_t scans = 0;
  std::uint64_t sonar_points = 0;
  double wall_s = 0;
};
// The dense stage's summary: points, scans, compute_wall_s.
nlohmann::json toJson(const DenseCloudResult& r);

// Sonar points of the combined model, map frame, with their ping index.
struct SonarPoints {
  PointCloud cloud;                 // intensity = detection strength
  std::vector<std::uint32_t> ping;  // per point
};

// trajectory[k] is the pose of scan seq[scan_indices[k]]. Vertex property `scan` = k,
// `source` = 0 (LiDAR); then, when given, the sonar points with `source` = 1 and `scan`
// = their ping. Returns after the file is committed (atomic rename).
DenseCloudResult writeDenseCloud(const ScanSequence& seq, const Trajectory& trajectory,
                                 const std::vector<std::size_t>& scan_indices,
                                 const std::filesystem::path& file, double max_range_m,
                                 Progress& progress, const SonarPoints* sonar = nullptr);

}  // namespace wl
