#include "core/sonar/beam_detector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/error.hpp"
#include "core/sonar/detector_common.hpp"
#include "core/sonar/echo_runs.hpp"

namespace wl::sonar {

BeamDetector::BeamDetector(const BeamParams& p, const NearRangeParams& near)
    : p_(p), near_(near), sidelobes_(p.sidelobes) {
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
      .sidelobes = &sidelobes_,
      .min_bin = static_cast<float>(shape_.first_bin)};
  std::vector<Detection> out;
  for (int b = 0; b < p.beams; ++b) detail::echoRuns(p, thr, b, o, out);
  return out;
}

void BeamDetector::calibrate(const Ping& bg) {
  shape_.reset(bg, near_, name());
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
  detail::maskNearRange(shape_.first_bin, bg.beams, ratio, 0.0f);  // its cells cannot fire
  const double cell_kappa = detail::calibrateFactor(std::move(ratio), p_.pfa, 1.0);
  thr_.resize(floor.size());
  const auto apply = [&](double k) {
    for (std::size_t i = 0; i < floor.size(); ++i) thr_[i] = static_cast<float>(k) * floor[i];
    detail::maskNearRange(shape_.first_bin, bg.beams, thr_);
  };
  const auto count = [&](double k) {
    apply(k);
    return runs(bg, thr_).size();
  };
  kappa_ = detail::calibrateOnDetections(count, detail::allowedDetections(bg, p_.pfa), cell_kappa);
  apply(kappa_);
}

std::vector<Detection> BeamDetector::detect(const Ping& ping) const {
  if (detail::isEmpty(ping)) return {};
  shape_.require(ping, name());
  return runs(ping, thr_);
}

EvidenceDetector::EvidenceDetector(const EvidenceParams& p, const NearRangeParams& near)
    : p_(p), near_(near), sidelobes_(p.sidelobes) {
  if (p_.floor_half_bins < 0 || p_.floor_half_beams < 0 || p_.window_half_beams < 0)
    throw UsageError(name() + ": negative window");
  if (p_.window_bins < 1 || p_.merge_gap < 0) throw UsageError(name() + ": window_bins >= 1");
  if (!(p_.edge_ratio > 0)) throw UsageError(name() + ": edge_ratio > 0");
  detail::requirePfa(p_.pfa, name());
}

void EvidenceDetector::evidence(const Ping& p, std::vector<float>& q, std::vector<float>& e) const {
  const int R = p.bins, B = p.beams, h = p_.window_half_beams, L = p_.window_bins;
  q.resize(p.intensity.size());
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = p.intensity[i] * inv_floor_[i];
  // Across beams (triangular weights, renormalised at the fan's edges), then forward
  // along range over the window. Past the last bin the window counts the noise's mean
  // ratio, 1: a window shortened there would average fewer cells and fire more often.
  thread_local std::vector<float> across;
  across.resize(q.size());
  for (int r = 0; r < R; ++r)
    for (int b = 0; b < B; ++b) {
      float s = 0, w = 0;
      for (int k = std::max(-h, -b); k <= std::min(h, B - 1 - b); ++k) {
        const auto wk = static_cast<float>(h + 1 - std::abs(k));
        s += wk * q[p.index(r, b + k)];
        w += wk;
      }
      across[p.index(r, b)] = s / w;
    }
  e.assign(q.size(), 0.0f);
  for (int b = 0; b < B; ++b) {
    float sum = static_cast<float>(L);  // [R, R + L): the noise's mean ratio
    for (int r = R - 1; r >= 0; --r) {  // sum over [r, r + L)
      sum += across[p.index(r, b)] - (r + L < R ? across[p.index(r + L, b)] : 1.0f);
      e[p.index(r, b)] = sum / static_cast<float>(L);
    }
  }
  detail::maskNearRange(shape_.first_bin, B, e, 0.0f);  // below kappa (>= 1): never an echo
  detail::maskNearRange(shape_.first_bin, B, q, 0.0f);  // below edge_ratio: never a leading edge
}

// The leading edge of the echo whose average is above kappa over [first, last]: its cells
// reach up to last + window_bins - 1; the edge is the first of them above edge_ratio and
// above rise_fraction x their peak, traced back while the cells before stay above
// trace_fraction x that level (and edge_ratio), at most trace_bins cells and not before
// first - 1, the crossing of the level it ends on interpolated from the cell before. With
// no cell above the level: the middle of the first window.
float EvidenceDetector::place(const Ping& p, const std::vector<float>& q, int b, int first,
                              int last) const {
  const int end = std::min(p.bins - 1, last + p_.window_bins - 1);
  float peak = 0;
  for (int r = first; r <= end; ++r) peak = std::max(peak, q[p.index(r, b)]);
  const float level = std::max(p_.edge_ratio, p_.rise_fraction * peak);
  for (int r = first; r <= end; ++r) {
    if (!(q[p.index(r, b)] > level)) continue;
    const float low = std::max(p_.edge_ratio, p_.trace_fraction * level);
    const int stop = std::max({0, first - 1, r - p_.trace_bins});
    float at = level;
    if (r > stop && q[p.index(r - 1, b)] > low) at = low;
    while (r > stop && q[p.index(r - 1, b)] > at) --r;
    if (r == 0) return 0;
    const float y0 = q[p.index(r - 1, b)] - at, y1 = q[p.index(r, b)] - at;
    const float f = y0 < 0 ? -y0 / (y1 - y0) : 0.0f;
    return static_cast<float>(r - 1) + std::clamp(f, 0.0f, 1.0f);
  }
  return static_cast<float>(first) + 0.5f * static_cast<float>(p_.window_bins - 1);
}

std::vector<Detection> EvidenceDetector::runs(const Ping& p, const std::vector<float>& q,
                                              const std::vector<float>& e, double kappa) const {
  std::vector<Detection> out;
  const auto k = static_cast<float>(kappa);
  for (int b = 0; b < p.beams; ++b) {
    int first = -1, last = -1, gap = 0;
    for (int r = 0; r <= p.bins; ++r) {
      const bool above = r < p.bins && e[p.index(r, b)] > k;
      if (above) {
        first = first < 0 ? r : first;
        last = r;
        gap = 0;
      } else if (first >= 0 && (r == p.bins || ++gap > p_.merge_gap)) {
        const float at =
            std::max(place(p, q, b, first, last), static_cast<float>(shape_.first_bin));
        const int cell = std::clamp(static_cast<int>(std::lround(at)), 0, p.bins - 1);
        if (!sidelobes_.isSidelobe(p, b, cell))
          out.push_back({b, at, static_cast<float>(p.at(cell, b))});
        first = -1;
        gap = 0;
      }
    }
  }
  // An echo's placement may reach past the next echo's start: keep them ordered.
  std::stable_sort(out.begin(), out.end(), [](const Detection& a, const Detection& c) {
    return a.beam != c.beam ? a.beam < c.beam : a.bin < c.bin;
  });
  return out;
}

void EvidenceDetector::calibrate(const Ping& bg) {
  shape_.reset(bg, near_, name());
  kappa_ = 1;
  inv_floor_.clear();
  sidelobes_.calibrate(bg);
  if (detail::isEmpty(bg)) return;
  const std::vector<float> floor = detail::boxMean(bg, p_.floor_half_bins, p_.floor_half_beams);
  inv_floor_.resize(floor.size());
  for (std::size_t i = 0; i < floor.size(); ++i)
    inv_floor_[i] = 1.0f / std::max(floor[i], 0.5f);  // a zero floor: one half-step of the ping
  std::vector<float> q, e;
  evidence(bg, q, e);
  const double cell_kappa = detail::calibrateFactor(e, p_.pfa, 1.0);
  const auto count = [&](double f) { return runs(bg, q, e, f).size(); };
  kappa_ = detail::calibrateOnDetections(count, detail::allowedDetections(bg, p_.pfa), cell_kappa);
}

std::vector<Detection> EvidenceDetector::detect(const Ping& ping) const {
  if (detail::isEmpty(ping)) return {};
  shape_.require(ping, name());
  thread_local std::vector<float> q, e;
  evidence(ping, q, e);
  return runs(ping, q, e, kappa_);
}

}  // namespace wl::sonar
