#include "core/mapping/scan_record.hpp"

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
  return r;
}

}  // namespace wl
