#include "core/eval/evaluation.hpp"

#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/common/error.hpp"
#include "core/eval/surface_distance.hpp"
#include "core/eval/surface_sampling.hpp"
#include "core/geometry/voxel_key.hpp"
#include "core/io/ply.hpp"
#include "core/io/tum.hpp"

namespace wl {
namespace {

namespace fs = std::filesystem;

// 21 bits per axis (cells of 2 cm span +-21 km); farther points share the edge cells.
std::uint64_t cellKey(const Eigen::Vector3f& p, double cell_m) {
  constexpr std::int32_t kHalf = 1 << 20;
  VoxelKey cell;
  for (int a = 0; a < 3; ++a) {
    const double c = std::floor(static_cast<double>(p[a]) / cell_m);
    cell[a] = static_cast<int>(std::clamp(c, -double(kHalf), double(kHalf - 1)));
  }
  return packVoxelKey(cell);
}

fs::path requireFile(const fs::path& file, const std::string& what) {
  if (!fs::is_regular_file(file)) throw InputError(file, "missing: " + what);
  return file;
}

}  // namespace

ReconstructionSamples samplesFromMesh(const TriangleMesh& mesh, double spacing_m,
                                      std::string source) {
  ReconstructionSamples out;
  out.source = std::move(source);
  out.input_elements = mesh.faceCount();
  out.points = sampleSurface(mesh, spacing_m).points;
  return out;
}

ReconstructionSamples samplesFromCloud(const PointCloud& cloud, double cell_m, std::string source) {
  ReconstructionSamples out;
  out.source = std::move(source);
  out.input_elements = cloud.size();
  if (!(cell_m > 0)) {
    out.points = cloud.points;
    return out;
  }
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    keyed[i] = {cellKey(cloud.points[i], cell_m), static_cast<std::uint32_t>(i)};
  tbb::parallel_sort(keyed.begin(), keyed.end());  // by key, then by index: first point first
  std::vector<std::uint32_t> keep;
  for (std::size_t i = 0; i < keyed.size(); ++i)
    if (i == 0 || keyed[i].first != keyed[i - 1].first) keep.push_back(keyed[i].second);
  std::sort(keep.begin(), keep.end());  // back to file order
  out.points.reserve(keep.size());
  for (std::uint32_t i : keep) out.points.push_back(cloud.points[i]);
  return out;
}

Evaluation evaluate(const Trajectory& result, const Trajectory& truth,
                    const ReconstructionSamples& rec, const TriangleMesh& truth_mesh,
                    const TruthDescription& desc, const EvaluationParams& p, Progress& progress) {
  return evaluate(result, truth, rec, truth_mesh, desc, nullptr, p, progress);
}

Evaluation evaluate(const Trajectory& result, const Trajectory& truth,
                    const ReconstructionSamples& rec, const TriangleMesh& truth_mesh,
                    const TruthDescription& desc, const ObservedPoints* observed,
                    const EvaluationParams& p, Progress& progress) {
  Evaluation ev;
  if (observed) {
    ev.observed_points = observed->points.size();
    ev.observed_lidar_points = observed->lidar;
    ev.observed_sonar_points = observed->sonar;
    if (observed->points.empty())
      ev.observed_note =
          "the observed truth surface holds no point: observed_pct is 0 and "
          "mesh_completeness_observed_pct null";
  } else {
    ev.observed_note =
        "no observed truth surface given: observed_pct and mesh_completeness_observed_pct are null";
  }
  ev.mesh_source = rec.source;
  ev.structure_rule = desc.structure_rule;
  ev.declared_lengths = desc.declared_lengths;

  progress.setStage("evaluate: trajectory");
  ev.trajectory = computeTrajectoryError(result, truth, p.trajectory);
  if (ev.trajectory.poses.size() == 0) return ev;
  ev.rpe = computeRelativePoseError(ev.trajectory.poses,
                                    truthPathDistances(truth, ev.trajectory.poses), p.rpe);

  // The reconstruction is in the result's map frame: bring it into the truth frame with
  // the same first-pose alignment as the trajectory.
  const Eigen::Isometry3f align = ev.trajectory.alignment.cast<float>();
  std::vector<Eigen::Vector3f> pts(rec.points.size());
  std::transform(rec.points.begin(), rec.points.end(), pts.begin(),
                 [&](const Eigen::Vector3f& q) { return align * q; });
  ev.reconstruction_samples = pts.size();

  // Observed points are in the truth (structure) frame already: no alignment. Their search
  // structure serves both the surface metrics and the observed characteristic lengths.
  std::optional<PointNeighbours> obs;
  if (observed) obs.emplace(observed->points);
  ev.surface = computeSurfaceMetrics(pts, truth_mesh, desc.structure_faces, obs ? &*obs : nullptr,
                                     p.surface, progress);

  // Characteristic lengths (truth.json's definitions, above the waterline): the truth
  // surface and the reconstruction samples nearest to above-water structure, measured by
  // the same robust estimator so its trimming affects both alike.
  std::vector<std::uint8_t> above_mask = desc.structure_faces;
  if (above_mask.empty()) above_mask.assign(truth_mesh.faces.size(), 1);
  for (std::size_t f = 0; f < above_mask.size() && !truth_mesh.face_submerged.empty(); ++f)
    if (truth_mesh.face_submerged[f]) above_mask[f] = 0;
  const SurfaceSamples truth_above =
      sampleSurface(truth_mesh, p.surface.truth_spacing_m, above_mask);
  ev.truth_lengths = measureLengths(truth_above.points, desc.waterline_z_m, p.lengths);
  std::vector<Eigen::Vector3f> rec_above;
  rec_above.reserve(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (ev.surface.reconstruction_part[i] == SurfaceMetrics::kAbove) rec_above.push_back(pts[i]);
  ev.reconstruction_lengths = measureLengths(rec_above, desc.waterline_z_m, p.lengths);
  if (!rec_above.empty())
    ev.ratio_error_pct = ratioErrorPct(ev.reconstruction_lengths, ev.truth_lengths);
  if (obs && !observed->points.empty()) {
    const std::vector<float> d = obs->nearestDistance(truth_above.points, progress);
    std::vector<Eigen::Vector3f> seen;
    for (std::size_t i = 0; i < d.size(); ++i)
      if (d[i] <= p.surface.completeness_threshold_m) seen.push_back(truth_above.points[i]);
    if (!seen.empty()) {
      ev.truth_lengths_observed = measureLengths(seen, desc.waterline_z_m, p.lengths);
      if (!rec_above.empty())
        ev.ratio_error_observed_pct =
            ratioErrorPct(ev.reconstruction_lengths, *ev.truth_lengths_observed);
    }
  }
  return ev;
}

Evaluation evaluateDirectories(const fs::path& result_dir, const fs::path& mission_dir,
                               const EvaluationParams& p, Progress& progress) {
  if (!fs::is_directory(result_dir))
    throw InputError(result_dir, "not a directory (expected a reconstruction output folder)");
  if (!fs::is_directory(mission_dir))
    throw InputError(mission_dir, "not a directory (expected a simulated mission folder)");
  const fs::path truth_dir = mission_dir / "truth";
  const fs::path result_traj = requireFile(
      result_dir / "trajectory.tum", "the reconstruction's trajectory (run reconstruct first)");
  const fs::path truth_traj = requireFile(
      truth_dir / "trajectory.tum", "the truth trajectory (only simulated missions have truth/)");
  const fs::path truth_mesh_file = requireFile(
      truth_dir / "structure.ply", "the truth mesh (only simulated missions have truth/)");
  const fs::path truth_json_file = requireFile(
      truth_dir / "truth.json", "the truth description (only simulated missions have truth/)");

  fs::path surface_file;
  for (const char* name : {"mesh.ply", "dense.ply", "map.ply"})
    if (fs::is_regular_file(result_dir / name)) {
      surface_file = result_dir / name;
      break;
    }
  if (surface_file.empty())
    throw InputError(result_dir / "mesh.ply",
                     "missing: no mesh.ply, dense.ply or map.ply in the result folder");

  progress.setStage("evaluate: reading");
  progress.message("reading " + result_traj.string());
  const Trajectory result = readTum(result_traj);
  const Trajectory truth = readTum(truth_traj);
  if (truth.empty()) throw InputError(truth_traj, "holds no pose");
  if (result.empty()) throw InputError(result_traj, "holds no pose");
  TriangleMesh truth_mesh = readPlyMesh(truth_mesh_file);
  if (truth_mesh.empty()) throw InputError(truth_mesh_file, "holds no face");
  TruthDescription desc =
      describeTruth(readTruthJson(truth_json_file), truth_mesh, truth_json_file);
  // Optional sea bed in the structure frame (fixed structures): reconstruction samples
  // nearest to it are sea bed returns, not structure errors.
  if (const fs::path seabed = truth_dir / "seabed.ply"; fs::is_regular_file(seabed))
    appendSeabed(truth_mesh, desc, readPlyMesh(seabed), "truth/seabed.ply appended as sea bed");

  progress.message("reading " + surface_file.string());
  const std::string source = surface_file.filename().string();
  const ReconstructionSamples rec =
      source == "mesh.ply"
          ? samplesFromMesh(readPlyMesh(surface_file), p.mesh_sample_spacing_m, source)
          : samplesFromCloud(readPlyCloud(surface_file), p.cloud_thin_cell_m, source);

  // The observed truth surface, when the simulator recorded it (older missions and real
  // data have none: the observed figures are then null and `details` says why).
  std::optional<ObservedPoints> observed;
  const fs::path observed_file = truth_dir / "observed.ply";
  if (fs::exists(observed_file)) {
    progress.message("reading " + observed_file.string());
    observed = readObservedPly(observed_file);
  }
  Evaluation ev =
      evaluate(result, truth, rec, truth_mesh, desc, observed ? &*observed : nullptr, p, progress);
  if (observed)
    ev.observed_file = "truth/observed.ply";
  else
    ev.observed_note =
        "truth/observed.ply absent (mission simulated before the observed surface was recorded, "
        "or not simulated): observed_pct and mesh_completeness_observed_pct are null";
  if (ev.trajectory.poses.size() == 0)
    throw InputError(result_traj,
                     "no pose's time stamp lies within the truth trajectory's time span (" +
                         truth_traj.string() + ")");
  return ev;
}

}  // namespace wl
