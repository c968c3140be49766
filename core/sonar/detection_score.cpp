#include "core/sonar/detection_score.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/common/error.hpp"

namespace wl::sonar {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
double ratio(double a, double b) { return b > 0 ? a / b : kNaN; }
// A truth range in metres as a bin of p (bin r is centred at binRange(r)); NaN stays NaN.
double toBin(const Ping& p, float range_m) {
  return (static_cast<double>(range_m) - p.range_start_m) / p.bin_size_m - 0.5;
}
}  // namespace

double DetectionScore::recallStructure() const { return ratio(structure_found, structure_echoes); }
double DetectionScore::recallSeabed() const { return ratio(seabed_found, seabed_echoes); }
double DetectionScore::precisionEcho() const {
  return truth_pings > 0 ? ratio(on_structure + on_seabed, detections) : kNaN;
}
double DetectionScore::precisionStructure() const {
  return ratio(on_structure, on_structure + false_alarms);
}
double DetectionScore::seabedShare() const {
  return truth_pings > 0 ? ratio(on_seabed, detections) : kNaN;
}
double DetectionScore::structureBiasBins() const {
  return ratio(structure_error_sum, on_structure);
}
double DetectionScore::structureMaeBins() const {
  return ratio(structure_abs_error_sum, on_structure);
}
double DetectionScore::falseAlarmsPerCellBackground() const {
  return ratio(background_detections, background_cells);
}
double DetectionScore::falseAlarmsPerCellQuiet() const {
  return ratio(quiet_detections, quiet_cells);
}
double DetectionScore::msPerPingMean() const {
  if (detect_s.empty()) return kNaN;
  return 1e3 * std::accumulate(detect_s.begin(), detect_s.end(), 0.0) / detect_s.size();
}
double DetectionScore::msPerPingMedian() const {
  if (detect_s.empty()) return kNaN;
  std::vector<double> v = detect_s;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return 1e3 * v[v.size() / 2];
}
double DetectionScore::msPerPingP95() const {
  if (detect_s.empty()) return kNaN;
  std::vector<double> v = detect_s;
  const auto k = v.begin() + static_cast<std::ptrdiff_t>(0.95 * (v.size() - 1));
  std::nth_element(v.begin(), k, v.end());
  return 1e3 * *k;
}
double DetectionScore::msPerPingMax() const {
  if (detect_s.empty()) return kNaN;
  return 1e3 * *std::max_element(detect_s.begin(), detect_s.end());
}

void scorePing(const Ping& ping, std::span<const Detection> dets,
               std::span<const float> structure_m, std::span<const float> seabed_m,
               const ScoreOptions& o, DetectionScore& s) {
  const auto B = static_cast<std::size_t>(ping.beams);
  if (structure_m.size() != B || seabed_m.size() != B)
    throw UsageError("scorePing: the truth row does not hold one range per beam");
  std::vector<double> ts(B), tg(B);
  std::vector<int> n_s(B, 0), n_g(B, 0), n_all(B, 0);
  std::vector<char> found_s(B, 0), found_g(B, 0);
  for (std::size_t b = 0; b < B; ++b) {
    ts[b] = toBin(ping, structure_m[b]);
    tg[b] = toBin(ping, seabed_m[b]);
    s.structure_echoes += std::isfinite(ts[b]);
    s.seabed_echoes += std::isfinite(tg[b]);
  }
  for (const Detection& d : dets) {
    if (d.beam < 0 || static_cast<std::size_t>(d.beam) >= B)
      throw UsageError("scorePing: detection in beam " + std::to_string(d.beam));
    const auto b = static_cast<std::size_t>(d.beam);
    ++n_all[b];
    const double es = d.bin - ts[b], eg = d.bin - tg[b];  // NaN where no echo
    const bool ms = std::abs(es) <= o.tolerance_bins, mg = std::abs(eg) <= o.tolerance_bins;
    found_s[b] |= ms;
    found_g[b] |= mg;
    if (ms && (!mg || std::abs(es) <= std::abs(eg))) {
      ++s.on_structure;
      s.duplicates += n_s[b]++ > 0;
      s.structure_error_sum += es;
      s.structure_abs_error_sum += std::abs(es);
    } else if (mg) {
      ++s.on_seabed;
      s.duplicates += n_g[b]++ > 0;
    } else {
      ++s.false_alarms;
    }
  }
  for (std::size_t b = 0; b < B; ++b) {
    s.structure_found += found_s[b];
    s.seabed_found += found_g[b];
    if (!std::isfinite(ts[b]) && !std::isfinite(tg[b])) {
      s.quiet_cells += ping.bins;
      s.quiet_detections += n_all[b];
    }
  }
  s.detections += static_cast<std::int64_t>(dets.size());
  ++s.truth_pings;
}

void scoreBackground(const Ping& bg, std::span<const Detection> dets, DetectionScore& s) {
  s.background_cells += static_cast<std::int64_t>(bg.bins) * bg.beams;
  s.background_detections += static_cast<std::int64_t>(dets.size());
}

DetectionScore scoreDetector(Detector& d, const Ping& background, std::span<const Ping> pings,
                             const EchoTruth* truth, const ScoreOptions& o) {
  using Clock = std::chrono::steady_clock;
  if (truth && (truth->pings != static_cast<int>(pings.size()) ||
                (!pings.empty() && truth->beams != pings.front().beams)))
    throw UsageError("scoreDetector: echo truth is " + std::to_string(truth->pings) + " x " +
                     std::to_string(truth->beams) + " for " + std::to_string(pings.size()) +
                     " pings");
  DetectionScore s;
  s.detector = d.name();
  const auto t0 = Clock::now();
  d.calibrate(background);
  s.calibrate_s = std::chrono::duration<double>(Clock::now() - t0).count();
  scoreBackground(background, d.detect(background), s);
  s.detect_s.reserve(pings.size());
  for (std::size_t i = 0; i < pings.size(); ++i) {
    const auto t1 = Clock::now();
    const std::vector<Detection> dets = d.detect(pings[i]);
    s.detect_s.push_back(std::chrono::duration<double>(Clock::now() - t1).count());
    if (!truth) {
      s.detections += static_cast<std::int64_t>(dets.size());
      continue;
    }
    const std::size_t row = i * static_cast<std::size_t>(truth->beams);
    const auto B = static_cast<std::size_t>(truth->beams);
    scorePing(pings[i], dets, std::span(truth->structure_m).subspan(row, B),
              std::span(truth->seabed_m).subspan(row, B), o, s);
  }
  s.pings = static_cast<std::int64_t>(pings.size());
  return s;
}

void accumulate(DetectionScore& a, const DetectionScore& b) {
  if (a.detector.empty()) a.detector = b.detector;
  a.pings += b.pings;
  a.truth_pings += b.truth_pings;
  a.detections += b.detections;
  a.structure_echoes += b.structure_echoes;
  a.structure_found += b.structure_found;
  a.seabed_echoes += b.seabed_echoes;
  a.seabed_found += b.seabed_found;
  a.on_structure += b.on_structure;
  a.on_seabed += b.on_seabed;
  a.false_alarms += b.false_alarms;
  a.duplicates += b.duplicates;
  a.structure_error_sum += b.structure_error_sum;
  a.structure_abs_error_sum += b.structure_abs_error_sum;
  a.quiet_cells += b.quiet_cells;
  a.quiet_detections += b.quiet_detections;
  a.background_cells += b.background_cells;
  a.background_detections += b.background_detections;
  a.calibrate_s += b.calibrate_s;
  a.detect_s.insert(a.detect_s.end(), b.detect_s.begin(), b.detect_s.end());
}

}  // namespace wl::sonar
