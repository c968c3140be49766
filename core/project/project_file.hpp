#pragma once
// The project file `.wlproj` (docs/formats.md "Project file"): JSON with a versioned
// schema ("format": "waterline-project", "version": 1). It holds what defines an
// inspection: the input (mission or scan folder), every parameter of the parameter table
// (core/pipeline/parameter_table.hpp, by key), the sonar-to-LiDAR extrinsics with their
// history, the reconstruction mode and result folder, the views' state and the
// measurements. Paths are stored relative to the project file's folder and are absolute
// in memory.
//
// Reading refuses, with an InputError naming the file: text that is not JSON, another
// format, a version this build does not know (the message gives the version found), a
// known key of the wrong type, an unknown or out-of-range parameter (the key named).
// Version 0, the pre-release layout (no extrinsic history, no views, no measurements,
// only the parameters that differ from the defaults), is migrated. Unknown top-level keys
// are ignored, as mission.json's are: newer writers may add some.
#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/pipeline/parameter_set.hpp"
#include "core/pipeline/stage.hpp"

namespace wl {

inline constexpr const char* kProjectFormat = "waterline-project";
inline constexpr int kProjectVersion = 1;  // written by this build
inline constexpr const char* kProjectExtension = ".wlproj";

// One value the sonar extrinsics took: where it came from and when it was applied.
struct ExtrinsicRecord {
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy_deg = Eigen::Vector3d::Zero();
  std::string time;  // UTC, ISO 8601: "2026-12-25T06:00:00Z"
  std::string how;   // "mission" (read from mission.json), "hand" (typed in), "refined" (calibrate)
  bool operator==(const ExtrinsicRecord&) const = default;
};

// A view's camera (world coordinates of the map frame, metres).
struct CameraState {
  std::array<double, 3> position{0, 0, 1};
  std::array<double, 3> focal_point{0, 0, 0};
  std::array<double, 3> view_up{0, 1, 0};
  double view_angle_deg = 30;
  bool operator==(const CameraState&) const = default;
};

// What a view shows and how (the GUI's display settings; names, not enum numbers).
struct ProjectView {
  int current_scan = 0;                // 0-based
  std::string colouring = "height";    // height | intensity | uniform | source
  std::string colour_map = "viridis";  // viridis | inferno | cool_warm | grey
  double point_size_px = 2.0;          // [1, 20]
  bool accumulate = false;             // scans 0..current merged
  std::optional<CameraState> camera;   // none: framed on open
  bool operator==(const ProjectView&) const = default;
};

struct Project {
  std::filesystem::path input;  // mission directory or scan folder (absolute)
  std::string input_kind;       // "mission" | "scans"
  ReconstructMode mode = ReconstructMode::Offline;
  ParameterSet parameters;                                // every key of the table
  std::vector<ExtrinsicRecord> extrinsics_history;        // oldest first
  std::filesystem::path result_dir;                       // absolute; empty: none chosen yet
  std::vector<ProjectView> views{ProjectView{}};          // at least one
  nlohmann::json measurements = nlohmann::json::array();  // schema in docs/formats.md
  int file_version = kProjectVersion;  // the version read (below kProjectVersion: migrated)
};

// The allowed names of ProjectView's colouring and colour_map.
const std::vector<std::string>& projectColourings();
const std::vector<std::string>& projectColourMaps();

// A project on `input` (a mission or scan folder; listing it must succeed: InputError
// otherwise) with `parameters` (defaults plus the user's changes). A mission with sonar
// gives the sonar extrinsics its value unless `parameters` set them, recorded as
// "mission"; extrinsics the user set are recorded as "hand".
Project newProject(const std::filesystem::path& input, const ParameterSet& parameters,
                   ReconstructMode mode = ReconstructMode::Offline);

// Reads and validates (and migrates version 0). InputError naming the file when refused.
Project readProjectFile(const std::filesystem::path& file);
// The result folder an input names (RESULT_DIR|PROJECT.wlproj, as `export` and `report`
// take it): the input itself, or a project file's result folder, the project then read
// into *project when given. InputError when the project names no result folder.
std::filesystem::path resultFolderOf(const std::filesystem::path& input,
                                     std::optional<Project>* project = nullptr);
// The same on `text` as the content of `file` (paths resolve against file's folder);
// migrated_time: the time a version-0 file's extrinsics get in their history record.
Project parseProjectText(const std::filesystem::path& file, std::string_view text,
                         const std::string& migrated_time = "1970-01-01T00:00:00Z");
// The version-1 document; paths relative to base_dir (absolute when on another root or
// base_dir is empty).
nlohmann::json projectToJson(const Project& p, const std::filesystem::path& base_dir);
// The version-1 document as the file holds it (one space indent, the keys in the order
// of docs/formats.md).
std::string projectText(const Project& p, const std::filesystem::path& base_dir);
// Writes the version-1 document atomically (core/io/atomic_file): a crash leaves the old
// file or the new one, never half of one.
void writeProjectFile(const std::filesystem::path& file, const Project& p);

// Appends a history record of the extrinsics the parameters hold now when they differ
// from the last record (or there is none); returns whether it did.
bool recordExtrinsics(Project& p, const std::string& how, const std::string& time);
// The extrinsics the parameters hold (sonar_to_lidar_translation_m, _rpy_deg).
ExtrinsicRecord currentExtrinsics(const ParameterSet& params);
// Now, UTC, ISO 8601 to the second.
std::string utcNowIso8601();

}  // namespace wl
