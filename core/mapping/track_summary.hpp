#pragma once
// The honest outcome of a registration run (report.json `track`): which share of the
// mission's time the trajectory covers, the intervals it lost and why, and how often the
// track was recovered. A time is tracked when a registered pose lies within half the map
// sampling period (dt_s / 2) plus one scan period of it: Algorithm 1's own spacing leaves
// every time tracked, a stretch of rejected or missing scans does not.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/mapping/scan_record.hpp"

namespace wl {

struct RecoveryCounts {
  int relocalisations = 0;  // the track recovered by global relocalisation
  int relocalisation_attempts = 0;
  int segments_started = 0;  // the track lost: a new segment in its own frame
  int segments_joined = 0;   // segments joined to the map when it was recognised again
};

struct LostInterval {
  double start_s = 0, end_s = 0;
  std::string reason;        // the most frequent rejection among its scans, or "no_scans"
  std::string recovered_by;  // "tracking", "relocalisation", "segment_join", "none" (end)
};

struct TrackSummary {
  double mission_start_s = 0, mission_end_s = 0;
  double tracked_pct = 0;
  std::vector<LostInterval> lost_intervals;
  RecoveryCounts recovery;
  int recoveries = 0;  // relocalisations + joined segments
  double min_tracked_pct = 90.0;
  bool ok() const { return tracked_pct >= min_tracked_pct; }
};

// scans: every scan looked at (sorted by time); [first_t, last_t]: the sequence's span.
TrackSummary summariseTrack(const std::vector<ScanRecord>& scans, double first_t, double last_t,
                            double dt_s, double period_s, const RecoveryCounts& recovery,
                            double min_tracked_pct);

nlohmann::json toJson(const TrackSummary& s);
nlohmann::json toJson(const RecoveryCounts& r);
// Missing keys read as 0 (results written before a count existed).
RecoveryCounts recoveryCountsFromJson(const nlohmann::json& j);
TrackSummary trackSummaryFromJson(const nlohmann::json& j);

}  // namespace wl
