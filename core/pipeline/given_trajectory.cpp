#include "core/pipeline/given_trajectory.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/common/error.hpp"
#include "core/common/stopwatch.hpp"
#include "core/io/tum.hpp"
#include "core/mapping/map_accumulator.hpp"
#include "core/mapping/register_sequence.hpp"
#include "core/mapping/scan_cache.hpp"
#include "core/pipeline/parameter_set.hpp"

namespace wl {
namespace {

using Clock = std::chrono::steady_clock;

// Row of the pose nearest in time to t within kPoseMatchTolerance_s, or npos.
// `poses` is sorted by time (readTum rejects time stamps that go backwards).
std::size_t matchPose(const Trajectory& poses, double t) {
  const auto it = std::lower_bound(poses.begin(), poses.end(), t,
                                   [](const StampedPose& p, double x) { return p.t < x; });
  std::size_t best = std::string::npos;
  double best_d = kPoseMatchTolerance_s;
  auto consider = [&](Trajectory::const_iterator c) {
    if (c == poses.end()) return;
    const double d = std::abs(c->t - t);
    if (d <= best_d) {
      best_d = d;
      best = static_cast<std::size_t>(c - poses.begin());
    }
  };
  consider(it);
  if (it != poses.begin()) consider(std::prev(it));
  return best;
}

std::string fixed(double v) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(3);
  o << v;
  return o.str();
}

}  // namespace

std::string trajectoryFileFingerprint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(file, "cannot open TUM trajectory (parameter trajectory_file, --trajectory)");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string bytes = ss.str();
  return hex64(fnv1a64(bytes)) + ":" + std::to_string(bytes.size());
}

namespace {

// The selection's next grid time after a scan used at t: the next multiple of dt (or t
// itself without dt).
double nextGridTime(double grid_t, double t, double tol, double dt_s) {
  if (dt_s <= 0) return t;
  while (grid_t <= t + tol) grid_t += dt_s;
  return grid_t;
}

// No scan time stamp met a pose: the file and the two time spans, so the user sees a
// clock or unit mismatch at once.
[[noreturn]] void throwNoMatch(const std::filesystem::path& file, const Trajectory& poses,
                               const ScanSequence& seq) {
  throw InputError(
      file, "no pose matches a scan time stamp within " + fixed(kPoseMatchTolerance_s * 1000) +
                " ms: the file's poses span " + fixed(poses.front().t) + " .. " +
                fixed(poses.back().t) + " s, the scans of " + seq.root().string() + " " +
                fixed(seq.timestamp(0)) + " .. " + fixed(seq.timestamp(seq.size() - 1)) + " s");
}

}  // namespace

SequenceRegistration registerFromTrajectory(const ScanSequence& seq,
                                            const std::filesystem::path& file,
                                            const RegistrationParams& p, Progress& progress) {
  const auto t_start = Clock::now();
  const Trajectory poses = readTum(file);
  if (poses.empty())
    throw InputError(file, "no pose in the TUM trajectory (only comments or blank lines)");
  SequenceRegistration out;
  out.scans_available = seq.size();
  MapAccumulator merged(p.cell_size_m);
  const double tol = 0.3 * scanPeriod(seq);
  // Scan selection of registerSequence (Algorithm 1 line 2 on time stamps): the next
  // multiple of dt after the last used scan; after a rejection, the very next scan.
  double grid_t = seq.empty() ? 0.0 : seq.timestamp(0);
  bool retry = false;
  ScanCache scans(seq, p);
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const double t = seq.timestamp(i);
    if (!retry && t < grid_t - tol) continue;
    progress.update(i, seq.size(), "scan " + std::to_string(i));
    const auto t0 = Clock::now();
    ScanRecord rec;
    rec.index = i;
    rec.t = t;
    const std::size_t row = matchPose(poses, t);
    if (row == std::string::npos) {
      rec.status = ScanStatus::NoPose;
    } else {
      const PreparedScan& scan = scans.get(i);
      // Prefetch the scan the selection takes next if this one is used.
      const double guess_t = nextGridTime(grid_t, t, tol, p.dt_s);
      std::size_t j = i + 1;
      while (p.dt_s > 0 && j < seq.size() && seq.timestamp(j) < guess_t - tol) ++j;
      scans.prefetch(j);
      rec.points_raw = scan.points_raw;
      rec.points_used = scan.points_used;
      rec.points_sampled = scan.sampled.size();
      if (scan.points_used < p.scan.min_points_per_scan || scan.sampled.empty()) {
        rec.status = ScanStatus::TooFewPoints;
      } else {
        rec.status = ScanStatus::Used;
        StampedPose sp = poses[row];
        sp.t = t;  // the scan's own stamp: later stages match scans by it
        out.trajectory.push_back(sp);
        out.used_indices.push_back(i);
        merged.add(scan.sampled, sp.pose);
      }
    }
    rec.wall_ms = msSince(t0);
    out.scans.push_back(rec);
    retry = rec.status != ScanStatus::Used;
    if (!retry) grid_t = nextGridTime(grid_t, t, tol, p.dt_s);
  }
  progress.update(seq.size(), seq.size(), "poses from " + file.filename().string());
  if (out.trajectory.empty() && !seq.empty() &&
      std::none_of(out.scans.begin(), out.scans.end(),
                   [](const ScanRecord& r) { return r.status != ScanStatus::NoPose; }))
    throwNoMatch(file, poses, seq);
  out.map = merged.cloud();
  out.wall_s = secondsSince(t_start);
  return out;
}

}  // namespace wl
