#pragma once
// Pieces the sonar detectors share (docs/sonar.md "Detection"): the geometry check, the
// calibration of a threshold factor for a false-alarm rate, the background's local mean
// and sub-bin refinement.
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/sonar/detection.hpp"
#include "core/sonar/detector_params.hpp"
#include "core/sonar/ping.hpp"

namespace wl::sonar::detail {

// True when p holds no samples (no bins or no beams): detectors answer nothing.
bool isEmpty(const Ping& p);
// The geometry a detector was calibrated on: the background's bins x beams and the
// first bin outside the near range (firstBin). Every detector's calibrate() starts with
// reset() and its detect() with require(), so a ping of another sonar (or one detected
// before any calibration) is refused the same way by all of them.
struct CalibratedShape {
  int bins = 0, beams = 0, first_bin = 0;
  // Throws UsageError naming `who` unless bg holds bins x beams samples; then records
  // its shape and first bin.
  void reset(const Ping& bg, const NearRangeParams& near, const std::string& who);
  // Throws UsageError naming `who` unless calibrated (bins > 0) and p has that shape.
  void require(const Ping& p, const std::string& who) const;
};
// Throws UsageError unless p's intensity holds bins x beams samples.
void requireSamples(const Ping& p, const std::string& who);
// The smallest factor a such that at most floor(pfa x n) of the n ratios exceed a (the
// ratio of a cell to its threshold statistic; +inf where the statistic is 0 and the cell
// is not). Never below `at_least`; capped at 1e6 when more than that fraction is +inf.
double calibrateFactor(std::vector<float> ratios, double pfa, double at_least);
// The smallest factor f in [1, hi] with count(f) <= allowed, count(f) being the number
// of detections on the background with thresholds f x the detector's base map: bisection
// on log f to 0.1 %. count is near enough monotone (a higher factor keeps fewer cells;
// it can split one run in two). hi must satisfy count(hi) <= allowed (the cell-level
// factor from calibrateFactor does: no detection without a cell above threshold).
double calibrateOnDetections(const std::function<std::size_t(double)>& count, std::size_t allowed,
                             double hi);
// floor(pfa x cells of p): the detections a calibrated detector may make on it.
std::size_t allowedDetections(const Ping& p, double pfa);
// Mean of p over (2 hb + 1) bins x (2 hw + 1) beams around every cell, clipped at the
// edges of the ping (row-major bins x beams).
std::vector<float> boxMean(const Ping& p, int half_bins, int half_beams);
// The first bin of p's geometry that is not near range (NearRangeParams): its centre at
// min_range_m or beyond and past the ring-down that bg's level shows (bg: the background
// ping; its per-bin median across the beams, looked at over its first quarter).
int firstBin(const Ping& bg, const NearRangeParams& n);
// Sets the values of the bins before `first` (bins x beams, row-major) to `value`; as
// thresholds, the default +inf: no cell there is ever above them.
void maskNearRange(int first, int beams, std::vector<float>& v,
                   float value = std::numeric_limits<float>::infinity());
// Offset in (-0.5, 0.5) of the vertex of the parabola through (-1, ym), (0, y0), (1, yp);
// 0 where the three do not make a maximum.
float parabolicOffset(float ym, float y0, float yp);
// Throws UsageError unless 0 < pfa < 0.5.
void requirePfa(double pfa, const std::string& who);

}  // namespace wl::sonar::detail
