#pragma once
// The ONE declarative parameter table of Waterline (docs/architecture.md, "Parameters").
// Every parameter of the reconstruction is a row here: key, label, type, unit, default,
// range, step, the stage whose result it invalidates, whether it is an expert one, and a
// one-line help text. The CLI flags (--<key with '_' as '-'>, plus a few older aliases),
// the JSON config, validation, the docs table (`waterline-cli reconstruct --help-params`) and the
// GUI panels are all generated from this table; nothing else lists parameters.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace wl {

enum class ParamType { Bool, Int, Double, Choice, Vec3, DoubleList, String };

// Stage names (the pipeline's stages). kStageNone: affects no result (e.g. threads).
inline constexpr const char* kStageRegistration = "registration";
inline constexpr const char* kStageRefinement = "refinement";  // offline pose graph
inline constexpr const char* kStageDense = "dense";
inline constexpr const char* kStageOccupancy = "occupancy";               // OctoMap fusion
inline constexpr const char* kStageOccupancyExport = "occupancy_export";  // threshold, export
inline constexpr const char* kStageMesh = "mesh";
inline constexpr const char* kStageSonar = "sonar";
inline constexpr const char* kStageNone = "none";

// One row of the table, written with designated initialisers so that every value is named:
//   {.key = "cell_size_m", .label = "Cell size", .type = T::Double, .unit = "m", ...}
// (C++20: the fields must appear in declaration order; omitted fields keep these defaults).
struct ParamSpec {
  std::string key;    // snake_case with unit suffix: cell_size_m
  std::string label;  // what people read (GUI, docs): "Cell size"; the unit is shown beside it
  ParamType type = ParamType::Double;
  std::string unit;  // "m", "s", "deg", "m/s", "" (dimensionless)
  nlohmann::json default_value;
  double min = 0, max = 0;           // inclusive range (Int/Double and every element of Vec3/list)
  double step = 0;                   // GUI spin-box step
  std::vector<std::string> choices;  // for Choice
  std::string stage;                 // the stage whose cached result it invalidates
  std::string group;                 // GUI grouping ("Registration", "Occupancy", ...)
  // An expert parameter (most are): the GUI lists it under its stage's Advanced section.
  // false: one of the seed paper's own parameters (cell size, dt, voxel size, occupancy
  // threshold, the sonar extrinsics) or a main choice (mesher), listed first.
  bool advanced = true;
  std::string help;  // one line
  // Older, shorter flags that still work (docs/cli.md): {"--cell-size"} for cell_size_m.
  std::vector<std::string> aliases;

  std::string flag() const;  // the CLI flag: "--" + key with '_' -> '-' (--cell-size-m)
};

// All parameters, in display order.
const std::vector<ParamSpec>& parameterTable();
// Row of key; throws wl::UsageError("unknown parameter ...") when absent.
const ParamSpec& parameterSpec(const std::string& key);
const ParamSpec* findParameterSpec(const std::string& key);

// "double", "int", "bool", "choice", "vec3", "list", "string"
std::string paramTypeName(ParamType t);
// The range as users read it: "[0.02, 5] m", "point_to_point|point_to_plane".
std::string paramRangeText(const ParamSpec& s);
// The whole table as a GitHub markdown table (docs/pipeline.md pastes this).
std::string parameterTableMarkdown();
// A stage's name as people read it: "Occupancy export" for occupancy_export, "General"
// for kStageNone (the GUI groups the parameters by stage under these titles).
std::string stageLabel(const std::string& stage);
// The stages the table's rows name, in the order the GUI shows them (the pipeline's
// order, kStageNone last).
std::vector<std::string> parameterStages();

}  // namespace wl
