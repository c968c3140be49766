#include "bench/registration/basin_scoring.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace wl::basin {

nlohmann::json poseJson(const Pose& p) {
  nlohmann::json a = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a.push_back(p.matrix()(r, c));
  return a;
}

Pose poseFromJson(const nlohmann::json& a) {
  Pose p = Pose::Identity();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) p.matrix()(r, c) = a.at(4 * r + c).get<double>();
  return p;
}

bool samePose(const BasinPair& pair, const Pose& a, const Pose& b) {
  const Pose d = a.inverse() * b;
  return d.matrix().allFinite() && d.translation().norm() < pair.success_m &&
         rotationAngleDeg(d.linear()) < kSuccessDeg;
}

Outcome score(const BasinPair& pair, const Pose& est, double wall_ms) {
  Outcome o;
  o.estimate = est;
  o.wall_ms = wall_ms;
  const Pose e = pair.truth.inverse() * est;
  o.err_m = e.translation().norm();
  o.err_deg = rotationAngleDeg(e.linear());
  if (!std::isfinite(o.err_m) || !std::isfinite(o.err_deg) || !e.matrix().allFinite()) {
    o.err_m = o.err_deg = std::numeric_limits<double>::infinity();
  }
  o.success = o.err_m < pair.success_m && o.err_deg < kSuccessDeg;
  return o;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string cellName(double t, double r) {
  char b[64];
  std::snprintf(b, sizeof b, "%.2g m / %.3g deg", t, r);
  return b;
}

std::string rowName(const std::string& method, double bound_lidar_m) {
  char b[32];
  std::snprintf(b, sizeof b, " @%.2g m", bound_lidar_m);
  return method + b;
}

}  // namespace wl::basin
