#pragma once
// (b) CFAR along range (docs/sonar.md "Detection"): per beam, the cell under test at bin
// r fires when its intensity exceeds alpha x Z, Z a statistic of the `train` cells on
// each side past `guard` cells: their mean (CA), the smaller (SO) or greater (GO) of the
// two sides' means, or the k-th smallest of them all (OS). Near the ends of the beam only
// the side that exists is used. alpha is calibrated on the background ping so that at
// most pfa detections per cell are made on it (8-bit pings are compressed, so alpha
// cannot come from the exponential-power formula). Cells that fire are grouped into
// echoes along the beam (runs, bridging gaps of up to merge_gap cells, at least min_run
// cells above threshold); each echo gives one detection, at its leading edge (threshold
// crossing, interpolated between the two cells around it, plus edge_offset_bins) or at
// its peak (parabolic sub-bin refinement). Bins in the near range (NearRangeParams)
// never fire. detect() may be called from several threads
// at once (its scratch buffers are per thread).
#include <vector>

#include "core/sonar/detection.hpp"
#include "core/sonar/detector_common.hpp"
#include "core/sonar/detector_params.hpp"
#include "core/sonar/sidelobe_test.hpp"

namespace wl::sonar {

class CfarDetector final : public Detector {
 public:
  explicit CfarDetector(const CfarParams& p = {}, const NearRangeParams& near = {});
  std::string name() const override;
  void calibrate(const Ping& background) override;
  std::vector<Detection> detect(const Ping& ping) const override;
  double alpha() const { return alpha_; }
  // The training statistic Z of every cell (bins x beams); +inf where there is no
  // training cell.
  void statistic(const Ping& ping, std::vector<float>& z) const;

 private:
  // alpha x Z where it decides (OS: exact only near the cells that may fire).
  void thresholds(const Ping& p, double alpha, std::vector<float>& thr) const;
  std::vector<Detection> runs(const Ping& p, const std::vector<float>& thr) const;
  CfarParams p_;
  NearRangeParams near_;
  SidelobeTest sidelobes_;
  detail::CalibratedShape shape_;
  double alpha_ = 1;
};

}  // namespace wl::sonar
