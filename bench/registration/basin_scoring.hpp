#pragma once
// How bench_basin scores a method's result: the error against the pair's truth, success
// (kSuccessLidarM / kSuccessBunnyM and kSuccessDeg), the same minimum as from the true
// pose; and the names and JSON of its tables.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/registration/basin_problems.hpp"

namespace wl::basin {

nlohmann::json poseJson(const Pose& p);  // row-major 4 x 4
Pose poseFromJson(const nlohmann::json& a);

struct Outcome {
  Pose estimate = Pose::Identity();
  double err_m = 0, err_deg = 0, wall_ms = 0;  // wall_ms <= 0: not run
  bool success = false;
  bool same_minimum = false;  // ends where the method ends from the true pose (start 0)
};

// a and b within the pair's success thresholds of each other.
bool samePose(const BasinPair& pair, const Pose& a, const Pose& b);
Outcome score(const BasinPair& pair, const Pose& est, double wall_ms);
double median(std::vector<double> v);  // NaN for none
std::string cellName(double t, double r);
std::string rowName(const std::string& method, double bound_lidar_m);

}  // namespace wl::basin
