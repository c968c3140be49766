#pragma once
// The whole evaluation of one reconstruction against a simulated mission's truth
// (`waterline-cli evaluate`; every figure is defined in docs/metrics.md):
// trajectory (ATE after first-pose alignment, RPE over fixed path distances), surface
// (accuracy, completeness, split at the waterline) and the characteristic-ratio error.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/common/progress.hpp"
#include "core/eval/characteristic_lengths.hpp"
#include "core/eval/observed_points.hpp"
#include "core/eval/relative_pose_error.hpp"
#include "core/eval/surface_metrics.hpp"
#include "core/eval/trajectory_error.hpp"
#include "core/eval/truth_description.hpp"
#include "core/geometry/mesh.hpp"
#include "core/geometry/point_cloud.hpp"

namespace wl {

struct EvaluationParams {
  TrajectoryErrorParams trajectory;
  RpeParams rpe;
  SurfaceMetricsParams surface;
  CharacteristicParams lengths;
  double mesh_sample_spacing_m = 0.02;  // reconstruction mesh: one sample per (2 cm)^2
  double cloud_thin_cell_m = 0.02;      // reconstruction cloud: at most one point per cell
};

// The reconstruction surface as samples in the result's map frame.
struct ReconstructionSamples {
  std::string source;  // "mesh.ply", "dense.ply", "map.ply" (or a test's name)
  std::vector<Eigen::Vector3f> points;
  std::size_t input_elements = 0;  // faces of the mesh or points of the cloud
};

ReconstructionSamples samplesFromMesh(const TriangleMesh& mesh, double spacing_m,
                                      std::string source);
// Keeps the first point (file order) of every occupied cell_m cube: deterministic, and
// accuracy then weighs surface area, not how often a spot was scanned.
ReconstructionSamples samplesFromCloud(const PointCloud& cloud, double cell_m, std::string source);

struct Evaluation {
  std::string mesh_source;
  std::size_t reconstruction_samples = 0;
  TrajectoryError trajectory;
  RelativePoseError rpe;
  SurfaceMetrics surface;
  std::string structure_rule;
  CharacteristicLengths reconstruction_lengths;           // measured in the truth-aligned frame
  CharacteristicLengths truth_lengths;                    // same estimator on the truth surface
  std::optional<CharacteristicLengths> declared_lengths;  // truth.json, for reference
  std::optional<double> ratio_error_pct;
  // The same estimator on the truth samples the sensors observed (within the completeness
  // tolerance of an observed point): the reference a perfect reconstruction of what was
  // seen would match, so the ratio error against it is the model's shape error without
  // the coverage term (docs/metrics.md). Empty without the observed truth surface.
  std::optional<CharacteristicLengths> truth_lengths_observed;
  std::optional<double> ratio_error_observed_pct;
  // Observed truth surface (truth/observed.ply; docs/metrics.md): the file used, its
  // point counts, or (observed_file empty) why observed_pct and
  // mesh_completeness_observed_pct are null.
  std::string observed_file;
  std::size_t observed_points = 0, observed_lidar_points = 0, observed_sonar_points = 0;
  std::string observed_note;
};

// In-memory evaluation. When no result pose matches the truth in time there is no
// alignment: the result then has trajectory.poses empty and nothing else measured.
Evaluation evaluate(const Trajectory& result, const Trajectory& truth,
                    const ReconstructionSamples& reconstruction, const TriangleMesh& truth_mesh,
                    const TruthDescription& truth_description, const EvaluationParams& p,
                    Progress& progress);
// The same with the observed truth surface (truth frame); nullptr: observed figures null.
Evaluation evaluate(const Trajectory& result, const Trajectory& truth,
                    const ReconstructionSamples& reconstruction, const TriangleMesh& truth_mesh,
                    const TruthDescription& truth_description, const ObservedPoints* observed,
                    const EvaluationParams& p, Progress& progress);

// Reads RESULT_DIR (trajectory.tum; mesh.ply, else dense.ply, else map.ply) and
// MISSION_DIR/truth (trajectory.tum, structure.ply, truth.json; observed.ply when
// present). Missing or bad files throw InputError naming the file.
Evaluation evaluateDirectories(const std::filesystem::path& result_dir,
                               const std::filesystem::path& mission_dir, const EvaluationParams& p,
                               Progress& progress);

}  // namespace wl
