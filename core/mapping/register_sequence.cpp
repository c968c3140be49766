#include "core/mapping/register_sequence.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>

namespace wl {

double scanPeriod(const ScanSequence& seq) {
  std::vector<double> d;
  for (std::size_t i = 1; i < seq.size(); ++i) d.push_back(seq.timestamp(i) - seq.timestamp(i - 1));
  if (d.empty()) return 0.1;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2] > 0 ? d[d.size() / 2] : 0.1;
}

std::size_t SequenceRegistration::rejected() const {
  return static_cast<std::size_t>(std::count_if(scans.begin(), scans.end(), [](const ScanRecord& r) {
    return r.status != ScanStatus::Used;
  }));
}

SequenceRegistration registerSequence(const ScanSequence& seq, const RegistrationParams& p,
                                      Progress& progress) {
  const auto t_start = std::chrono::steady_clock::now();
  SequenceRegistration out;
  out.scans_available = seq.size();
  OnlineRegistration reg(p);
  const double tol = 0.3 * scanPeriod(seq);
  auto prepare = [&seq, &p](std::size_t i) { return prepareScan(seq.load(i), i, p); };

  // Prefetch: the scan after the current one at the nominal step (a guess; when the
  // guess is wrong the scan is loaded synchronously).
  auto nextCandidate = [&](std::size_t i, double next_t) {
    std::size_t j = i + 1;
    while (j < seq.size() && seq.timestamp(j) < next_t - tol) ++j;
    return j;
  };
  std::future<PreparedScan> ahead;
  std::size_t ahead_index = seq.size();

  // grid_t: the next multiple of dt after the last used scan. retry: the last scan looked
  // at was rejected, so the very next one is taken.
  double grid_t = seq.empty() ? 0.0 : seq.timestamp(0);
  bool retry = false;
  auto advanceGrid = [&](double t_used) {
    // Every scan while bootstrapping (no velocity yet: the first step's bound of
    // max_speed * dt reaches a jetty's pillar period and can alias), then every dt.
    // The dt grid stays that of the first used scan (multiples of dt after it).
    const bool bootstrap = !reg.trajectory().empty() && p.bootstrap_s > 0 &&
                           t_used - reg.trajectory().front().t < p.bootstrap_s - tol;
    if (p.dt_s <= 0 || bootstrap) {
      grid_t = t_used;  // every scan
      return;
    }
    // The first multiple of dt after t_used (+ tol) on the first used scan's grid.
    const double t0 = reg.trajectory().empty() ? grid_t : reg.trajectory().front().t;
    grid_t = t0 + p.dt_s * (std::floor((t_used + tol - t0) / p.dt_s) + 1.0);
  };
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const double t = seq.timestamp(i);
    if (!retry && t < grid_t - tol) continue;
    progress.update(i, seq.size(), "scan " + std::to_string(i));
    PreparedScan scan;
    if (ahead.valid() && ahead_index == i) {
      scan = ahead.get();
    } else {
      if (ahead.valid()) ahead.wait();  // never leave a task reading behind
      ahead = {};
      scan = prepare(i);
    }
    // Prefetch the scan the selection takes next if this one is used.
    double guess_t = grid_t;
    if (p.dt_s > 0)
      while (guess_t <= t + tol) guess_t += p.dt_s;
    const std::size_t j = nextCandidate(i, p.dt_s > 0 ? guess_t : t);
    if (j < seq.size()) {
      ahead = std::async(std::launch::async, prepare, j);
      ahead_index = j;
    }
    ScanRecord rec = reg.add(scan);
    out.scans.push_back(rec);
    retry = rec.status != ScanStatus::Used;
    if (!retry) advanceGrid(t);
  }
  if (ahead.valid()) ahead.wait();
  progress.update(seq.size(), seq.size(), "registered");
  out.trajectory = reg.trajectory();
  out.used_indices = reg.usedIndices();
  out.map = reg.mergedMap();
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return out;
}

}  // namespace wl
