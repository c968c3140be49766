#include "core/mapping/track_summary.hpp"

#include <algorithm>
#include <map>

namespace wl {

TrackSummary summariseTrack(const std::vector<ScanRecord>& scans, double first_t, double last_t,
                            double dt_s, double period_s, const RecoveryCounts& recovery,
                            double min_tracked_pct) {
  TrackSummary s;
  s.mission_start_s = first_t;
  s.mission_end_s = last_t;
  s.recovery = recovery;
  s.recoveries = recovery.relocalisations + recovery.segments_joined;
  s.min_tracked_pct = min_tracked_pct;
  const double span = last_t - first_t;
  const double reach = 0.5 * std::max(dt_s, period_s) + period_s;
  std::vector<const ScanRecord*> posed;
  for (const ScanRecord& r : scans)
    if (hasPose(r.status)) posed.push_back(&r);
  // Covered stretches [t - reach, t + reach] around every pose; the rest of the span is lost.
  std::vector<std::pair<double, double>> gaps;  // uncovered, within [first_t, last_t]
  double covered_until = first_t;
  std::vector<std::size_t> after_pose;  // index into posed of the pose that ends each gap
  for (std::size_t k = 0; k < posed.size(); ++k) {
    const double a = posed[k]->t - reach;
    if (a > covered_until) {
      gaps.emplace_back(covered_until, a);
      after_pose.push_back(k);
    }
    covered_until = std::max(covered_until, posed[k]->t + reach);
  }
  if (covered_until < last_t) {
    gaps.emplace_back(covered_until, last_t);
    after_pose.push_back(posed.size());
  }
  double lost = 0;
  for (std::size_t g = 0; g < gaps.size(); ++g) {
    LostInterval li;
    li.start_s = gaps[g].first;
    li.end_s = std::min(gaps[g].second, last_t);
    if (li.end_s - li.start_s < 0.5 * period_s) continue;  // rounding of the time stamps
    lost += li.end_s - li.start_s;
    // Reason: the most frequent status of the scans looked at in the interval (widened by
    // the reach, since the scans that failed sit just after the last pose).
    std::map<std::string, int> count;
    for (const ScanRecord& r : scans)
      if (!hasPose(r.status) && r.t >= li.start_s - reach && r.t <= li.end_s + reach)
        ++count[scanStatusName(r.status)];
    li.reason = "no_scans";
    int best = 0;
    for (const auto& [name, n] : count)
      if (n > best) {
        best = n;
        li.reason = name;
      }
    if (after_pose[g] >= posed.size())
      li.recovered_by = "none";
    else if (posed[after_pose[g]]->relocalised)
      li.recovered_by = "relocalisation";
    else if (posed[after_pose[g]]->segment > 0)
      li.recovered_by = "segment_join";
    else
      li.recovered_by = "tracking";
    s.lost_intervals.push_back(li);
  }
  s.tracked_pct =
      span > 0 ? 100.0 * std::clamp(1.0 - lost / span, 0.0, 1.0) : (posed.empty() ? 0.0 : 100.0);
  return s;
}

nlohmann::json toJson(const TrackSummary& s) {
  nlohmann::json lost = nlohmann::json::array();
  for (const auto& l : s.lost_intervals)
    lost.push_back({{"start_s", l.start_s},
                    {"end_s", l.end_s},
                    {"reason", l.reason},
                    {"recovered_by", l.recovered_by}});
  nlohmann::json j = {{"tracked_pct", s.tracked_pct},
                      {"min_tracked_pct", s.min_tracked_pct},
                      {"ok", s.ok()},
                      {"mission_start_s", s.mission_start_s},
                      {"mission_end_s", s.mission_end_s},
                      {"lost_intervals", lost},
                      {"recoveries", s.recoveries}};
  j.update(toJson(s.recovery));
  return j;
}

nlohmann::json toJson(const RecoveryCounts& r) {
  return {{"relocalisations", r.relocalisations},
          {"relocalisation_attempts", r.relocalisation_attempts},
          {"segments_started", r.segments_started},
          {"segments_joined", r.segments_joined}};
}

RecoveryCounts recoveryCountsFromJson(const nlohmann::json& j) {
  RecoveryCounts r;
  r.relocalisations = j.value("relocalisations", 0);
  r.relocalisation_attempts = j.value("relocalisation_attempts", 0);
  r.segments_started = j.value("segments_started", 0);
  r.segments_joined = j.value("segments_joined", 0);
  return r;
}

TrackSummary trackSummaryFromJson(const nlohmann::json& j) {
  TrackSummary s;
  s.tracked_pct = j.at("tracked_pct").get<double>();
  s.min_tracked_pct = j.value("min_tracked_pct", 90.0);
  s.mission_start_s = j.value("mission_start_s", 0.0);
  s.mission_end_s = j.value("mission_end_s", 0.0);
  for (const auto& l : j.at("lost_intervals"))
    s.lost_intervals.push_back({l.at("start_s").get<double>(), l.at("end_s").get<double>(),
                                l.value("reason", std::string()),
                                l.value("recovered_by", std::string())});
  s.recoveries = j.value("recoveries", 0);
  s.recovery = recoveryCountsFromJson(j);
  return s;
}

}  // namespace wl
