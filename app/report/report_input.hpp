#pragma once
// What an inspection report is made of (docs/cli.md "report"), read from a result folder
// or a project file's result folder: report.json (required), metrics.json (optional,
// from `evaluate`), the mission's mission.json and truth/truth.json when the input was a
// mission, mesh.ply, occupancy.ply and map.ply when present, and a project's sonar
// extrinsics history. Reading is all or nothing: a missing report.json or a damaged file
// is a wl::InputError naming the file (exit 3), before any page is drawn.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/mesh.hpp"
#include "core/geometry/point_cloud.hpp"
#include "core/occupancy/occupancy_export.hpp"
#include "core/project/project_file.hpp"
#include "core/surface/mesh_cleanup.hpp"

namespace wl::report {

struct ReportInput {
  std::filesystem::path result_dir;         // absolute
  std::filesystem::path project_file;       // empty unless the input was a project file
  nlohmann::json report;                    // report.json
  std::optional<nlohmann::json> metrics;    // metrics.json
  std::filesystem::path mission_dir;        // report.json "input" when it holds mission.json
  std::optional<nlohmann::json> mission;    // mission.json
  std::optional<nlohmann::json> truth;      // truth/truth.json
  std::optional<TriangleMesh> mesh;         // mesh.ply
  MeshTopology topology;                    // of mesh (zero without one)
  std::optional<OccupiedVoxels> occupancy;  // occupancy.ply
  PointCloud map;                           // map.ply (drawn when there is no mesh)
  std::vector<ExtrinsicRecord> extrinsics_history;  // the project's, oldest first

  // The structure or mission name: mission.json `name`, else the input folder's name.
  std::string title() const;
};

// input: a result folder or a project file (.wlproj: its result folder). Throws
// wl::InputError naming the file that is missing or bad.
ReportInput loadReportInput(const std::filesystem::path& input);

}  // namespace wl::report
