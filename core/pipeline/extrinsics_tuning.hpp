#pragma once
// The workbench's hand tuning of the sonar-to-LiDAR extrinsics (docs/user-guide.md
// "Tuning the sonar extrinsics"; docs/sonar.md "Re-projection", "Consistency score"):
// a combined result's cached trajectory, LiDAR map and sonar detections loaded once, the
// Reprojector and the LiDAR's vertical faces built once, and then for any extrinsics and
// clock offset the detections placed again in the map frame and scored against the faces,
// in a few tens of milliseconds on the demo mission.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/pipeline/calibration_run.hpp"
#include "core/sonar/consistency.hpp"
#include "core/sonar/reprojection.hpp"

namespace wl {

// The consistency score of one set of extrinsics with the parts the tuning panel shows.
struct TuningScore {
  double rms_m = 0;     // the score: RMS of the capped leading-edge residuals (consistency.hpp)
  double median_m = 0;  // median of the capped residuals of the matched points
  double inlier_fraction = 0;             // matched points with residual below the cap
  std::uint64_t points = 0, matched = 0;  // points with a pose; those with a face near
};

class ExtrinsicsTuning {
 public:
  // Loads a combined result folder (loadCalibrationInputs: InputError naming the file for
  // a result without a sonar stage, a gone stage cache or an unknown water surface).
  explicit ExtrinsicsTuning(const std::filesystem::path& result_dir);
  ~ExtrinsicsTuning();

  const CalibrationInputs& inputs() const { return *in_; }
  std::size_t detections() const { return in_->detections.bearing_rad.size(); }
  std::size_t lidarFaces() const { return index_->planes(); }
  double capM() const { return index_->capM(); }

  // Every detection in the map frame for e (NaN where its ping has no pose; the order of
  // detections.bin) written into *points, and their score. Not thread-safe: it reuses
  // its buffers.
  TuningScore evaluate(const sonar::Extrinsics& e, std::vector<Eigen::Vector3f>* points);

 private:
  std::unique_ptr<CalibrationInputs> in_;  // the Reprojector keeps references into it
  std::unique_ptr<sonar::Reprojector> reprojector_;
  std::unique_ptr<sonar::LidarSurfaceIndex> index_;
  sonar::Reprojector::Frames frames_;
  std::vector<float> residuals_;
};

}  // namespace wl
