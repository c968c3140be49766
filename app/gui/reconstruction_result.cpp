#include "app/gui/reconstruction_result.hpp"

#include <QCoreApplication>
#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/common/error.hpp"
#include "core/common/progress.hpp"
#include "core/io/json_file.hpp"
#include "core/io/ply.hpp"
#include "core/io/tum.hpp"
#include "core/occupancy/occupancy_export.hpp"
#include "core/pipeline/parameter_table.hpp"

namespace wl::gui {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

double parameterFrom(const json& report, const std::string& key) {
  if (report.contains("parameters") && report["parameters"].contains(key) &&
      report["parameters"][key].is_number())
    return report["parameters"][key].get<double>();
  return parameterSpec(key).default_value.get<double>();
}

// report.json scans_detail[]: every scan without a pose (status neither used nor tracked).
std::vector<RejectedScan> rejectedScans(const json& report, const fs::path& file) {
  std::vector<RejectedScan> out;
  if (!report.contains("scans_detail") || !report["scans_detail"].is_array()) return out;
  std::uint64_t record = 0;
  for (const auto& s : report["scans_detail"]) {
    // Every type checked before get<>(): a library type_error would not name the file.
    if (!s.is_object() || !s.contains("status") || !s["status"].is_string() || !s.contains("t") ||
        !s["t"].is_number())
      throw InputError(file, "scans_detail entry without status (a string) and t (a number)",
                       std::nullopt, record);
    if (s.contains("index") && !s["index"].is_number_unsigned())
      throw InputError(file, "scans_detail entry whose index is not a non-negative integer",
                       std::nullopt, record);
    const std::string status = s["status"].get<std::string>();
    if (status != "used" && status != "tracked")
      out.push_back({s.value("index", std::size_t{0}), s["t"].get<double>(), status});
    ++record;
  }
  return out;
}

QString count(std::size_t n) {
  if (n >= 1'000'000) return QString::number(n / 1e6, 'f', 1) + QLatin1Char('M');
  if (n >= 10'000) return QString::number(n / 1000) + QLatin1Char('k');
  return QString::number(n);
}

}  // namespace

PointCloud strideSubsample(const PointCloud& c, std::size_t budget) {
  if (budget == 0 || c.size() <= budget) return c;
  const std::size_t k = (c.size() + budget - 1) / budget;
  PointCloud out;
  out.timestamp_s = c.timestamp_s;
  out.reserve(c.size() / k + 1);
  for (std::size_t i = 0; i < c.size(); i += k) {
    out.points.push_back(c.points[i]);
    if (c.hasIntensity()) out.intensity.push_back(c.intensity[i]);
    if (c.hasNormals()) out.normals.push_back(c.normals[i]);
    if (c.hasSource()) out.source.push_back(c.source[i]);
  }
  return out;
}

ReconstructionResult loadReconstructionResult(const fs::path& dir, std::size_t dense_budget,
                                              Progress& progress) {
  ReconstructionResult r;
  r.out_dir = dir;
  constexpr std::uint64_t kSteps = 6;
  progress.setStage("load");
  progress.update(0, kSteps, "report.json");
  if (fs::exists(dir / "report.json")) {
    r.report = readJsonFile(dir / "report.json");
    r.files.push_back("report.json");
    if (r.report.contains("input") && r.report["input"].is_string())
      r.input = r.report["input"].get<std::string>();
    r.rejected = rejectedScans(r.report, dir / "report.json");
    if (r.report.contains("track") && r.report["track"].is_object()) {
      const json& t = r.report["track"];
      if (t.contains("tracked_pct") && t["tracked_pct"].is_number())
        r.tracked_pct = t["tracked_pct"].get<double>();
      if (t.contains("lost_intervals") && t["lost_intervals"].is_array())
        for (const auto& l : t["lost_intervals"])
          if (l.is_object() && l.contains("start_s") && l.contains("end_s") &&
              l["start_s"].is_number() && l["end_s"].is_number())
            r.lost_intervals.emplace_back(l["start_s"].get<double>(), l["end_s"].get<double>());
    }
  }
  r.voxel_size_m = parameterFrom(r.report, "voxel_m");
  r.occupancy_threshold = parameterFrom(r.report, "occupancy_threshold");

  progress.update(1, kSteps, "trajectory.tum");
  if (fs::exists(dir / "trajectory.tum")) {
    r.trajectory = readTum(dir / "trajectory.tum");
    r.files.push_back("trajectory.tum");
    std::sort(r.trajectory.begin(), r.trajectory.end(),
              [](const auto& a, const auto& b) { return a.t < b.t; });
    if (!r.trajectory.empty())
      for (const auto& s : r.rejected)
        r.rejected_poses.push_back({s.t, interpolate(r.trajectory, s.t)});
  }
  progress.update(2, kSteps, "map.ply");
  if (fs::exists(dir / "map.ply")) {
    r.map = readPlyCloud(dir / "map.ply");
    r.files.push_back("map.ply");
  }
  progress.update(3, kSteps, "dense.ply");
  if (fs::exists(dir / "dense.ply")) {
    PointCloud dense = readPlyCloud(dir / "dense.ply");
    r.dense_points_in_file = dense.size();
    r.dense = strideSubsample(dense, dense_budget);
    r.files.push_back("dense.ply");
  }
  progress.update(4, kSteps, "occupancy.ply");
  if (fs::exists(dir / "occupancy.ply")) {
    OccupiedVoxels v = readOccupancyPly(dir / "occupancy.ply");
    r.occupancy_centres = std::move(v.centres);
    r.occupancy_probability = std::move(v.probability);
    r.files.push_back("occupancy.ply");
  }
  progress.update(5, kSteps, "mesh.ply");
  if (fs::exists(dir / "mesh.ply")) {
    r.mesh = readPlyMesh(dir / "mesh.ply");
    r.files.push_back("mesh.ply");
  }
  progress.update(kSteps, kSteps);
  return r;
}

Trajectory ReconstructionResult::trajectoryWithRejected(std::vector<std::size_t>* marked) const {
  Trajectory all = trajectory;
  all.insert(all.end(), rejected_poses.begin(), rejected_poses.end());
  std::vector<std::size_t> order(all.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return all[a].t < all[b].t; });
  Trajectory out;
  if (marked) marked->clear();
  for (std::size_t i : order) {
    if (i >= trajectory.size() && marked) marked->push_back(out.size());
    out.push_back(all[i]);
  }
  return out;
}

bool ReconstructionResult::ran(const std::string& stage) const {
  return std::any_of(stages.begin(), stages.end(),
                     [&](const StageRecord& s) { return s.name == stage && !s.cached; });
}

bool ReconstructionResult::cached(const std::string& stage) const {
  return std::any_of(stages.begin(), stages.end(),
                     [&](const StageRecord& s) { return s.name == stage && s.cached; });
}

QString summaryText(const ReconstructionResult& r) {
  const auto tr = [](const char* s) {
    return QCoreApplication::translate("ReconstructionResult", s);
  };
  QStringList parts;
  parts << tr("%1 poses").arg(r.trajectory.size());
  parts << tr("%1 rejected").arg(r.rejected.size());
  if (!r.lost_intervals.empty())
    parts << tr("track lost %1 time(s), %2 % tracked")
                 .arg(r.lost_intervals.size())
                 .arg(r.tracked_pct, 0, 'f', 1);
  if (!r.map.empty()) parts << tr("map %1 points").arg(count(r.map.size()));
  if (r.dense_points_in_file) {
    QString d = tr("dense %1 points").arg(count(r.dense_points_in_file));
    if (r.dense.size() < r.dense_points_in_file) d += tr(" (%1 shown)").arg(count(r.dense.size()));
    parts << d;
  }
  if (r.hasOccupancy()) parts << tr("%1 voxels").arg(count(r.occupancy_probability.size()));
  if (r.mesh) parts << tr("mesh %1 faces").arg(count(r.mesh->faceCount()));
  QStringList ran, reused;
  for (const auto& s : r.stages) (s.cached ? reused : ran) << QString::fromStdString(s.name);
  if (!ran.isEmpty()) parts << tr("ran: %1").arg(ran.join(QStringLiteral(", ")));
  if (!reused.isEmpty()) parts << tr("cached: %1").arg(reused.join(QStringLiteral(", ")));
  return parts.join(QStringLiteral("; "));
}

}  // namespace wl::gui
