#include "core/sonar/beam_detector.hpp"

#include <limits>

#include "core/common/error.hpp"
#include "core/sonar/detector_common.hpp"
#include "core/sonar/echo_runs.hpp"

namespace wl::sonar {

BeamDetector::BeamDetector(const BeamParams& p) : p_(p), sidelobes_(p.sidelobes) {
  if (p_.floor_half_bins < 0 || p_.floor_half_beams < 0)
    throw UsageError(name() + ": negative noise-floor window");
  if (p_.min_run < 1) throw UsageError(name() + ": min_run must be at least 1");
  if (!(p_.rise_fraction >= 0 && p_.rise_fraction <= 1) || p_.rise_bins < 0)
    throw UsageError(name() + ": rise_fraction in [0, 1], rise_bins >= 0");
  detail::requirePfa(p_.pfa, name());
}

std::vector<Detection> BeamDetector::runs(const Ping& p, const std::vector<float>& thr) const {
  const detail::EchoRunOptions o{
      .merge_gap = 0,
      .min_run = p_.peak ? 1 : p_.min_run,
      .pick = p_.peak ? detail::RunPick::Strongest : detail::RunPick::First,
      .peak = p_.peak,
      .refine = p_.refine,
      .edge_offset_bins = p_.edge_offset_bins,
      .rise_fraction = p_.rise_fraction,
      .rise_bins = p_.rise_bins,
      .peak_offset_bins = p_.peak_offset_bins,
      .sidelobes = &sidelobes_};
  std::vector<Detection> out;
  for (int b = 0; b < p.beams; ++b) detail::echoRuns(p, thr, b, o, out);
  return out;
}

void BeamDetector::calibrate(const Ping& bg) {
  detail::requireSamples(bg, name());
  bins_ = bg.bins;
  beams_ = bg.beams;
  kappa_ = 1;
  thr_.clear();
  sidelobes_.calibrate(bg);
  if (detail::isEmpty(bg)) return;
  const std::vector<float> floor = detail::boxMean(bg, p_.floor_half_bins, p_.floor_half_beams);
  std::vector<float> ratio(floor.size());
  for (std::size_t i = 0; i < ratio.size(); ++i) {
    const float x = bg.intensity[i];
    ratio[i] =
        floor[i] > 0 ? x / floor[i] : (x > 0 ? std::numeric_limits<float>::infinity() : 0.0f);
  }
  const double cell_kappa = detail::calibrateFactor(std::move(ratio), p_.pfa, 1.0);
  thr_.resize(floor.size());
  const auto count = [&](double k) {
    for (std::size_t i = 0; i < floor.size(); ++i) thr_[i] = static_cast<float>(k) * floor[i];
    return runs(bg, thr_).size();
  };
  kappa_ = detail::calibrateOnDetections(count, detail::allowedDetections(bg, p_.pfa), cell_kappa);
  for (std::size_t i = 0; i < floor.size(); ++i) thr_[i] = static_cast<float>(kappa_) * floor[i];
}

std::vector<Detection> BeamDetector::detect(const Ping& ping) const {
  if (detail::isEmpty(ping)) return {};
  detail::requireShape(ping, bins_, beams_, name());
  return runs(ping, thr_);
}

}  // namespace wl::sonar
