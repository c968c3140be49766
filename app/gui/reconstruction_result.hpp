#pragma once
// What the GUI shows of one reconstruction, read back from the output files of
// docs/contract.md ("Reconstruction outputs") after a run: trajectory.tum, map.ply, dense.ply,
// occupancy.ply (with `probability`), mesh.ply and report.json. Every file is optional:
// whichever exist are loaded, so the GUI shows what the pipeline's stages produced
// (registration and dense only, or occupancy and mesh as well).
#include <QString>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/mesh.hpp"
#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"
#include "core/pipeline/stage.hpp"

namespace wl {
class Progress;
}

namespace wl::gui {

// One scan the registration rejected (report.json scans_detail[] with a status other than
// used or tracked).
struct RejectedScan {
  std::size_t index = 0;  // index in the scan sequence
  double t = 0;           // time stamp, s
  std::string reason;     // "too_few_points", "low_goodness", ...
};

struct ReconstructionResult {
  std::filesystem::path input, out_dir;
  Trajectory trajectory;               // trajectory.tum: one pose per registered scan (map frame)
  std::vector<RejectedScan> rejected;  // from report.json
  // report.json track: the tracked share of the mission and the intervals lost.
  double tracked_pct = 100.0;
  std::vector<std::pair<double, double>> lost_intervals;
  Trajectory rejected_poses;  // where they were: the trajectory interpolated at their t
  PointCloud map;             // map.ply (Algorithm 1)
  PointCloud dense;           // dense.ply, every k-th point when over the display budget
  std::size_t dense_points_in_file = 0;
  PointCloud occupancy_centres;  // occupancy.ply
  std::vector<float> occupancy_probability;
  double voxel_size_m = 0;           // report.json parameters.voxel_m
  double occupancy_threshold = 0.5;  // report.json parameters.occupancy_threshold
  std::optional<TriangleMesh> mesh;  // mesh.ply
  std::vector<StageRecord> stages;   // the pipeline's stages of this run (cached = re-used)
  nlohmann::json report;             // report.json
  std::vector<std::string> files;    // output files found and loaded

  // trajectory and rejected_poses merged in time order; *marked = indices of the rejected.
  Trajectory trajectoryWithRejected(std::vector<std::size_t>* marked) const;
  bool ran(const std::string& stage) const;     // the stage ran now (not served from cache)
  bool cached(const std::string& stage) const;  // the stage was served from the cache
  bool hasOccupancy() const { return !occupancy_probability.empty(); }
};

// Reads the outputs found in out_dir. dense_budget: most dense points kept for display
// (every k-th point beyond it). Throws wl::InputError naming the file on a bad file;
// calls progress.update() between files (cancellable).
ReconstructionResult loadReconstructionResult(const std::filesystem::path& out_dir,
                                              std::size_t dense_budget, Progress& progress);

// Default display budget for the dense cloud (points).
inline constexpr std::size_t kDenseDisplayBudget = 3'000'000;

// Every k-th point so that at most budget remain (all channels kept consistent).
PointCloud strideSubsample(const PointCloud& cloud, std::size_t budget);

// One line for the status bar: "12 poses, 2 rejected, map 40k, dense 1.2M, ...".
QString summaryText(const ReconstructionResult& r);

}  // namespace wl::gui
