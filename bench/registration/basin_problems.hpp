#pragma once
// The registration problems of bench_basin (bench_basin.cpp has the whole rule): pairs of
// scans with a known answer (simulated LiDAR scans, the Stanford bunny's neighbours) and
// the perturbed starts every method is run from.
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"
#include "core/mapping/online_registration.hpp"

namespace wl::basin {

inline constexpr double kBunnyLengthScale = 0.01;  // bunny length = LiDAR length x this
// Success thresholds (LiDAR; the bunny's translation threshold is its acceptance bound of
// tests/registration/test_icp_real_data, 2 mm, not 5 cm x kBunnyLengthScale = 0.5 mm).
inline constexpr double kSuccessLidarM = 0.05, kSuccessBunnyM = 0.002, kSuccessDeg = 0.5;
inline constexpr double kStartTransM[] = {0.0, 0.25, 0.5, 1.0};  // LiDAR units
inline constexpr double kStartRotDeg[] = {0.0, 2.5, 5.0, 10.0};

// One registration problem: source -> target with a known answer.
struct BasinPair {
  std::string name;
  std::string set;            // "simulated" or "real"
  PointCloud target, source;  // prepared, points only (no normals: each method estimates its own)
  Pose truth = Pose::Identity();  // source -> target
  double length_scale = 1.0;      // 1 (LiDAR) or kBunnyLengthScale
  double success_m = kSuccessLidarM;
  // LiDAR pairs: the scans as the pipeline's registration sees them and its parameters,
  // for methods that run the whole per-scan registration.
  std::optional<PreparedScan> target_scan, source_scan;
  const RegistrationParams* params = nullptr;
};

// One start of one pair, with the budget every method gets from it.
struct Start {
  int id = 0;
  double trans_m = 0, rot_deg = 0;  // nominal magnitude cell (LiDAR units)
  Pose initial = Pose::Identity();  // source -> target
  double bound_m = 1.5;             // correspondence bound (already scaled for the pair)
  int max_iterations = 60;
};

// The perturbation of one start before scaling: unit directions.
struct StartRule {
  int id = 0;
  double trans_m = 0, rot_deg = 0;
  Eigen::Vector3d t_dir = Eigen::Vector3d::UnitX(), r_axis = Eigen::Vector3d::UnitZ();
};

// The starts: the (0, 0) cell once, k directions for every other cell of kStartTransM x
// kStartRotDeg, drawn cell by cell from std::mt19937_64(seed).
std::vector<StartRule> drawStarts(int k, std::uint64_t seed);
// D of a start: rotation about its axis, translation along its direction x length_scale.
Pose perturbation(const StartRule& r, double length_scale);
// Scans i and j (j ~ gap_s later) of each requested time of a mission, prepared as the
// pipeline's registration prepares them; truth from truth/trajectory.tum.
std::vector<BasinPair> simulatedPairs(const std::filesystem::path& mission,
                                      const std::string& scene, const std::vector<double>& times_s,
                                      double gap_s, const RegistrationParams& rp);
// The neighbouring pairs of tests/registration/test_icp_real_data (at most count).
std::vector<BasinPair> bunnyPairs(const std::filesystem::path& data, int count, double cell_m,
                                  const RegistrationParams& rp);

}  // namespace wl::basin
