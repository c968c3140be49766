#pragma once
// (a) The seed paper's background filter (Sec. 4.3, Fig. 9; docs/sonar.md "Detection"),
// the baseline the other detectors are scored against.
//
// Our reading of the paper's text: "dividing the background intensity map into 6
// clusters ... based on the background intensity map" clusters the background by
// intensity, and "For robustness, we do not compare the object intensity map and
// background intensity map per pixel" rules out clustering raw speckled pixels (that
// would be a per-pixel comparison in disguise), so the clusters are areas of one noise
// level: the background is box-averaged to remove speckle, then its cells are split
// into K intensity clusters by 1-D k-means (Fig. 9(b) shows such areas). "The most
// frequent intensity in each region" is the mode of the raw background intensities of
// the region's cells, and a cell of a ping is kept when its intensity is strictly
// higher than the mode of the region it falls in ("higher than the threshold").
//
// The paper places every kept cell; the harness scores one echo per beam, so the kept
// cells are reduced per beam to the strongest kept cell (default) or the first. The mode
// of Rayleigh noise is its scale, which about 61 % of noise cells exceed, so the first
// kept cell of a beam is almost always noise near the sonar; the strongest is the echo
// when there is one, placed peak_offset_bins from that cell (half the pulse: the truth
// is the echo's leading edge). No sub-bin refinement (the paper has none).
#include <cstdint>
#include <vector>

#include "core/sonar/detection.hpp"
#include "core/sonar/detector_common.hpp"
#include "core/sonar/detector_params.hpp"

namespace wl::sonar {

class RegionFilterDetector final : public Detector {
 public:
  explicit RegionFilterDetector(const RegionFilterParams& p = {}, const NearRangeParams& near = {});
  std::string name() const override;
  void calibrate(const Ping& background) override;
  std::vector<Detection> detect(const Ping& ping) const override;
  // Per background cell (bins x beams): its region, 0 = the quietest.
  const std::vector<std::uint8_t>& regionMap() const { return label_; }
  // Per region: the threshold (the mode, times the calibrated factor when pfa > 0).
  const std::vector<float>& regionThresholds() const { return region_thr_; }
  double factor() const { return factor_; }  // regions_pfa: the calibrated factor; else 1

 private:
  void calibrateFactorOn(const Ping& background);
  RegionFilterParams p_;
  NearRangeParams near_;
  detail::CalibratedShape shape_;  // bins before shape_.first_bin are near range: never kept
  double factor_ = 1;
  std::vector<std::uint8_t> label_;
  std::vector<float> region_thr_;
  std::vector<float> cell_thr_;  // per cell: its region's threshold
};

// 1-D k-means of values into k clusters (centres ascending, initialised at the
// quantiles, Lloyd iterations on the sorted values); returns each value's cluster.
std::vector<std::uint8_t> kmeans1d(const std::vector<float>& values, int k);

}  // namespace wl::sonar
