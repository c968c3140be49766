#pragma once
// Stage "registration": Algorithm 1 over the scan sequence (core/mapping). Files in its
// cache folder: trajectory.tum, map.ply, registration.json (every scan's record).
#include <filesystem>
#include <vector>

#include "core/mapping/online_registration.hpp"
#include "core/mapping/scan_record.hpp"
#include "core/mapping/track_summary.hpp"
#include "core/pipeline/stage.hpp"

namespace wl {

// The registration parameters of the table (cell_size_m, dt_s, icp_*, bounds...).
RegistrationParams registrationParamsFrom(const ParameterSet& p);

// What later stages read from the registration stage's folder.
struct RegistrationFiles {
  Trajectory trajectory;                  // every registered scan (map and tracking), map frame
  std::vector<std::size_t> used_indices;  // ScanSequence index of each pose
  std::vector<ScanRecord> scans;          // every scan looked at
  std::size_t scans_available = 0;
  RecoveryCounts recovery;
  // The map scans only (status used): what Algorithm 2 projects (dense, occupancy, mesh).
  Trajectory map_trajectory;
  std::vector<std::size_t> map_indices;
};
RegistrationFiles loadRegistrationFiles(const std::filesystem::path& stage_dir);

class RegistrationStage : public Stage {
 public:
  std::string name() const override { return kStageRegistration; }
  std::vector<std::string> inputs(ReconstructMode) const override { return {}; }
  std::string revision() const override { return "8"; }
  bool runsIn(ReconstructMode, const ParameterSet&) const override { return true; }
  // With trajectory_file set: the file's content fingerprint (given_trajectory.hpp).
  std::string externalInputKey(const ParameterSet& params) const override;
  std::vector<std::string> outputs() const override { return {"trajectory.tum", "map.ply"}; }
  // Parameters impossible for this input, refused before any stage runs (UsageError naming
  // the parameter, its value and what it must be): a scan interval dt_s above 0 but below
  // the input's scan period (it would take every scan, as 0 says), and a map voxel larger
  // than the map radius (the map would hold at most one voxel around the vehicle).
  void checkInput(const ScanSequence& scans, const ParameterSet& params) const override;
  // ICP (registerSequence), or the poses of trajectory_file (registerFromTrajectory).
  nlohmann::json run(StageContext& ctx) override;
};

// Stage "dense": Algorithm 2 lines 6-7, dense.ply (offline and combined modes).
class DenseStage : public Stage {
 public:
  std::string name() const override { return kStageDense; }
  // combined: the sonar points follow the LiDAR points with source 1.
  std::vector<std::string> inputs(ReconstructMode m) const override {
    if (m == ReconstructMode::Combined) return {kStageRefinement, kStageSonar};
    return {kStageRefinement};
  }
  bool runsIn(ReconstructMode m, const ParameterSet&) const override {
    return m != ReconstructMode::Online;
  }
  std::vector<std::string> outputs() const override { return {"dense.ply"}; }
  nlohmann::json run(StageContext& ctx) override;
};

}  // namespace wl
