#include "app/report/report_input.hpp"

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"
#include "core/io/ply.hpp"
#include "core/io/read_cloud.hpp"

namespace fs = std::filesystem;

namespace wl::report {
namespace {

// The keys every page relies on; a report.json without them is not a finished run's.
void checkReport(const fs::path& file, const nlohmann::json& r) {
  if (!r.is_object()) throw InputError(file, "not a JSON object (expected a run's report.json)");
  for (const char* key : {"parameters", "stages", "scans", "waterline_version"})
    if (!r.contains(key))
      throw InputError(file, std::string("key \"") + key +
                                 "\" missing: not the report.json of a finished reconstruction");
  if (!r["parameters"].is_object() || !r["stages"].is_object() || !r["scans"].is_object())
    throw InputError(file, "keys \"parameters\", \"stages\" and \"scans\" must be objects");
}

std::optional<nlohmann::json> optionalJson(const fs::path& file) {
  if (!fs::exists(file)) return std::nullopt;
  nlohmann::json j = readJsonFile(file);
  if (!j.is_object()) throw InputError(file, "not a JSON object");
  return j;
}

}  // namespace

std::string ReportInput::title() const {
  if (mission && mission->contains("name") && (*mission)["name"].is_string() &&
      !(*mission)["name"].get<std::string>().empty())
    return (*mission)["name"].get<std::string>();
  const std::string in = report.value("input", std::string());
  if (!in.empty()) return fs::path(in).lexically_normal().filename().string();
  return result_dir.filename().string();
}

ReportInput loadReportInput(const fs::path& input) {
  ReportInput in;
  std::optional<Project> project;
  const fs::path dir = resultFolderOf(input, &project);
  if (project) {
    in.project_file = fs::absolute(input).lexically_normal();
    in.extrinsics_history = project->extrinsics_history;
  }
  if (!fs::is_directory(dir))
    throw InputError(dir, "not a directory (expected a reconstruction's result folder)");
  in.result_dir = fs::absolute(dir).lexically_normal();
  const fs::path report_file = in.result_dir / "report.json";
  if (!fs::is_regular_file(report_file))
    throw InputError(report_file,
                     "missing: the folder holds no finished reconstruction "
                     "(run waterline-cli reconstruct first)");
  in.report = readJsonFile(report_file);
  checkReport(report_file, in.report);
  in.metrics = optionalJson(in.result_dir / "metrics.json");

  if (in.report.contains("input") && in.report["input"].is_string()) {
    const fs::path mission_dir = in.report["input"].get<std::string>();
    if (fs::is_regular_file(mission_dir / "mission.json")) {
      in.mission_dir = mission_dir;
      in.mission = optionalJson(mission_dir / "mission.json");
      in.truth = optionalJson(mission_dir / "truth" / "truth.json");
    }
  }
  if (const fs::path f = in.result_dir / "mesh.ply"; fs::exists(f)) {
    in.mesh = readPlyMesh(f);
    in.topology = meshTopology(*in.mesh);
  }
  if (const fs::path f = in.result_dir / "occupancy.ply"; fs::exists(f)) {
    in.occupancy = readOccupancyPly(f);
    // occupancy.ply holds the centres only; the run's voxel size is a parameter.
    const auto& voxel = in.report["parameters"].value("voxel_m", nlohmann::json());
    if (!(in.occupancy->voxel_size_m > 0) && voxel.is_number())
      in.occupancy->voxel_size_m = voxel.get<double>();
    if (!(in.occupancy->voxel_size_m > 0))
      throw InputError(report_file,
                       "parameters.voxel_m missing: the voxel size of occupancy.ply is unknown");
  }
  if (const fs::path f = in.result_dir / "map.ply"; !in.mesh && fs::exists(f))
    in.map = readPlyCloud(f);
  return in;
}

}  // namespace wl::report
