#pragma once
// (c) One detection per beam against a fixed threshold map (docs/sonar.md "Detection"):
// the background's local noise floor, the box mean over (2 floor_half_bins + 1) bins x
// (2 floor_half_beams + 1) beams around every cell (it follows the near-field ring-down
// and the gain rising with range, and the noisier fan edges), times kappa, calibrated on
// the background so that it gives at most pfa detections per cell. "edge" reports the
// first echo of each beam (min_run cells above threshold, bridging no gap) at its
// threshold crossing, interpolated between the two cells around it, plus
// edge_offset_bins; "peak" reports the strongest
// echo of each beam at its peak, parabolic or centroid sub-bin refinement. Bins in the
// near range (NearRangeParams) never fire, for these and EvidenceDetector.
#include <vector>

#include "core/sonar/detection.hpp"
#include "core/sonar/detector_common.hpp"
#include "core/sonar/detector_params.hpp"
#include "core/sonar/sidelobe_test.hpp"

namespace wl::sonar {

class BeamDetector final : public Detector {
 public:
  explicit BeamDetector(const BeamParams& p = {}, const NearRangeParams& near = {});
  std::string name() const override { return p_.peak ? "peak" : "edge"; }
  void calibrate(const Ping& background) override;
  std::vector<Detection> detect(const Ping& ping) const override;
  double kappa() const { return kappa_; }
  const std::vector<float>& threshold() const { return thr_; }  // per cell, bins x beams

 private:
  std::vector<Detection> runs(const Ping& p, const std::vector<float>& thr) const;
  BeamParams p_;
  NearRangeParams near_;
  SidelobeTest sidelobes_;
  detail::CalibratedShape shape_;
  double kappa_ = 1;
  std::vector<float> thr_;
};

// (d) 2-D evidence against the background (EvidenceParams): the ratio of each cell to the
// background's local mean, averaged forward over the pulse and across neighbouring
// beams; every run above kappa (calibrated on the background for pfa) is an echo, placed
// in its own beam at the rise of its cells' ratio (place(), EvidenceParams). Runs the
// side-lobe test takes for side lobes are dropped (off by default).
class EvidenceDetector final : public Detector {
 public:
  explicit EvidenceDetector(const EvidenceParams& p = {}, const NearRangeParams& near = {});
  std::string name() const override { return "edge_2d"; }
  void calibrate(const Ping& background) override;
  std::vector<Detection> detect(const Ping& ping) const override;
  double kappa() const { return kappa_; }
  // The ratio of every cell of p to the floor (bins x beams) and its 2-D average.
  void evidence(const Ping& p, std::vector<float>& ratio, std::vector<float>& avg) const;

 private:
  std::vector<Detection> runs(const Ping& p, const std::vector<float>& ratio,
                              const std::vector<float>& avg, double kappa) const;
  float place(const Ping& p, const std::vector<float>& ratio, int b, int first, int last) const;
  EvidenceParams p_;
  NearRangeParams near_;
  SidelobeTest sidelobes_;
  detail::CalibratedShape shape_;
  double kappa_ = 1;
  std::vector<float> inv_floor_;  // 1 / the background's local mean, per cell
};

}  // namespace wl::sonar
