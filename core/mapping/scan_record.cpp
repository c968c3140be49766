#include "core/mapping/scan_record.hpp"

#include <map>

#include "core/common/error.hpp"

namespace wl {

namespace {
constexpr ScanStatus kAll[] = {ScanStatus::Used,
                               ScanStatus::TooFewPoints,
                               ScanStatus::NotConverged,
                               ScanStatus::LowGoodness,
                               ScanStatus::ImplausibleJump,
                               ScanStatus::NoPose,
                               ScanStatus::HighResidual,
                               ScanStatus::Tracked,
                               ScanStatus::BeyondMotionBound,
                               ScanStatus::UnjoinedSegment,
                               ScanStatus::LowOverlap,
                               ScanStatus::Doubtful};
}

const char* scanStatusName(ScanStatus s) {
  switch (s) {
    case ScanStatus::Used:
      return "used";
    case ScanStatus::TooFewPoints:
      return "too_few_points";
    case ScanStatus::NotConverged:
      return "not_converged";
    case ScanStatus::LowGoodness:
      return "low_goodness";
    case ScanStatus::ImplausibleJump:
      return "implausible_jump";
    case ScanStatus::NoPose:
      return "no_pose";
    case ScanStatus::HighResidual:
      return "high_residual";
    case ScanStatus::Tracked:
      return "tracked";
    case ScanStatus::BeyondMotionBound:
      return "beyond_motion_bound";
    case ScanStatus::UnjoinedSegment:
      return "unjoined_segment";
    case ScanStatus::LowOverlap:
      return "low_overlap";
    case ScanStatus::Doubtful:
      return "doubtful";
  }
  return "?";
}

ScanStatus scanStatusFromName(const std::string& name) {
  for (ScanStatus s : kAll)
    if (name == scanStatusName(s)) return s;
  throw Error("unknown scan status '" + name + "'");
}

nlohmann::json toJson(const ScanRecord& r) {
  return {{"index", r.index},
          {"t", r.t},
          {"used", r.status == ScanStatus::Used},
          {"status", scanStatusName(r.status)},
          {"points_raw", r.points_raw},
          {"points_used", r.points_used},
          {"points_sampled", r.points_sampled},
          {"registered", r.registered},
          {"iterations", r.iterations},
          {"converged", r.converged},
          {"goodness", r.goodness},
          {"residual_m", r.residual_m},
          {"overlap", r.overlap},
          {"degeneracy", r.degeneracy},
          {"correspondences", r.correspondences},
          {"bound_m", r.bound_m},
          {"correction_m", r.correction_m},
          {"correction_deg", r.correction_deg},
          {"correction_xyz_m",
           {r.correction_xyz_m.x(), r.correction_xyz_m.y(), r.correction_xyz_m.z()}},
          {"free_axis", {r.free_axis.x(), r.free_axis.y(), r.free_axis.z()}},
          {"wall_ms", r.wall_ms},
          {"attempts", r.attempts},
          {"doubtful", r.doubtful},
          {"relocalised", r.relocalised},
          {"segment", r.segment}};
}

ScanRecord scanRecordFromJson(const nlohmann::json& j) {
  ScanRecord r;
  r.index = j.at("index").get<std::size_t>();
  r.t = j.at("t").get<double>();
  r.status = scanStatusFromName(j.at("status").get<std::string>());
  r.points_raw = j.at("points_raw").get<std::size_t>();
  r.points_used = j.at("points_used").get<std::size_t>();
  r.points_sampled = j.at("points_sampled").get<std::size_t>();
  r.registered = j.at("registered").get<bool>();
  r.iterations = j.at("iterations").get<int>();
  r.converged = j.at("converged").get<bool>();
  r.goodness = j.at("goodness").get<double>();
  r.residual_m = j.at("residual_m").get<double>();
  r.overlap = j.at("overlap").get<double>();
  r.degeneracy = j.at("degeneracy").get<double>();
  r.correspondences = j.at("correspondences").get<std::size_t>();
  r.bound_m = j.at("bound_m").get<double>();
  r.correction_m = j.at("correction_m").get<double>();
  r.correction_deg = j.at("correction_deg").get<double>();
  r.wall_ms = j.at("wall_ms").get<double>();
  // Optional keys: a missing one takes its default.
  r.attempts = j.value("attempts", 1);
  r.doubtful = j.value("doubtful", false);
  r.relocalised = j.value("relocalised", false);
  r.segment = j.value("segment", 0);
  auto vec3 = [&](const char* key, Eigen::Vector3d& v) {
    if (!j.contains(key)) return;
    const nlohmann::json& a = j.at(key);
    if (!a.is_array() || a.size() != 3)
      throw Error(std::string("scans_detail: ") + key + " is not a 3-vector");
    v = {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
  };
  vec3("correction_xyz_m", r.correction_xyz_m);
  vec3("free_axis", r.free_axis);
  return r;
}

nlohmann::json scanSummaryJson(const std::vector<ScanRecord>& scans, std::size_t available) {
  std::map<std::string, int> reasons;
  int used = 0, tracked = 0;
  for (const auto& r : scans) {
    if (r.status == ScanStatus::Used)
      ++used;
    else if (r.status == ScanStatus::Tracked)
      ++tracked;
    else
      ++reasons[scanStatusName(r.status)];
  }
  nlohmann::json by_reason = nlohmann::json::object();
  for (ScanStatus s : kAll)  // every reason, counted or not
    if (s != ScanStatus::Used && s != ScanStatus::Tracked)
      by_reason[scanStatusName(s)] = reasons[scanStatusName(s)];
  // used: merged into the map (Algorithm 1's dt grid); tracked: registered between them
  // for their pose only.
  return {{"available", available},
          {"read", scans.size()},
          {"used", used},
          {"tracked", tracked},
          {"rejected", static_cast<int>(scans.size()) - used - tracked},
          {"rejected_by_reason", by_reason}};
}

nlohmann::json icpSummaryJson(const std::vector<ScanRecord>& scans) {
  double g = 0, it = 0, res = 0, conv = 0;
  int n = 0;
  for (const auto& r : scans) {
    if (!r.registered) continue;
    g += r.goodness;
    it += r.iterations;
    res += r.residual_m;
    conv += r.converged ? 1 : 0;
    ++n;
  }
  const double d = n ? n : 1;
  return {{"registrations", n},
          {"goodness_mean", g / d},
          {"iterations_mean", it / d},
          {"residual_mean_m", res / d},
          {"converged_share", conv / d}};
}

}  // namespace wl
