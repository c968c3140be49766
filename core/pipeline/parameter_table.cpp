#include "core/pipeline/parameter_table.hpp"

#include <algorithm>
#include <sstream>
#include <utility>

#include "core/common/error.hpp"
#include "core/mapping/offline_refinement.hpp"
#include "core/occupancy/occupancy_params.hpp"
#include "core/pipeline/choice_names.hpp"
#include "core/pipeline/parameter_rows.hpp"
#include "core/surface/mesher.hpp"
#include "core/surface/mesher_input.hpp"

namespace wl {
namespace {

using nlohmann::json;

// Rows laid out by hand, several named fields to a line (clang-format would give each its own).
// A row leaves out the fields it does not need: GCC's -Wextra would warn for each of them.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
// clang-format off
// Tracking and recovery
void addTrackingRows(std::vector<ParamSpec>& t) {
  using T = ParamType;
  const RegistrationParams R;
  const char* reg = kStageRegistration;
  t.push_back({.key = "adaptive_tracking", .label = "Adaptive tracking",
               .type = T::Bool, .default_value = R.tracking.adaptive,
               .stage = reg, .group = "Tracking",
               .help = "register scans between the dt grid's scans when the motion outruns one "
                       "registration (a fast turn, a failed or doubtful registration), down to "
                       "the sensor's rate; they carry a pose but do not enter the map"});
  t.push_back({.key = "tracking_rotation_budget", .label = "Tracking rotation budget",
               .type = T::Double,
               .default_value = R.tracking.rotation_budget_share, .min = 0.05, .max = 1.0,
               .step = 0.05, .stage = reg, .group = "Tracking",
               .help = "share of attitude_search_yaw_deg the rotation predicted until the next "
                       "scan may reach; a faster turn registers tracking scans in between"});
  t.push_back({.key = "relocalise_after_failures", .label = "Relocalise after failures",
               .type = T::Int,
               .default_value = R.recovery.failures_before_relocalise, .min = 1, .max = 1000,
               .step = 1, .stage = reg, .group = "Tracking",
               .help = "after this many consecutive failed scans at the sensor's rate, "
                       "relocalise globally against the map (FPFH features and sample consensus)"});
  t.push_back({.key = "segment_after_s", .label = "New segment after",
               .type = T::Double, .unit = "s",
               .default_value = R.recovery.segment_after_s, .min = 0.1, .max = 3600.0, .step = 0.5,
               .stage = reg, .group = "Tracking",
               .help = "when relocalisation fails for this long, start a new segment in its own "
                       "frame, joined to the map once the structure is recognised again"});
  t.push_back({.key = "min_tracked_pct", .label = "Minimum tracked share",
               .type = T::Double, .unit = "%",
               .default_value = R.tracking.min_tracked_pct, .min = 0.0, .max = 100.0, .step = 1.0,
               .stage = kStageNone, .group = "Tracking",
               .help = "below this share of the mission's time tracked, reconstruct warns and "
                       "exits 4"});
}

// Offline refinement (pose graph)
void addRefinementRows(std::vector<ParamSpec>& t) {
  using T = ParamType;
  const RefinementParams RF;
  const char* refine = kStageRefinement;
  t.push_back({.key = "refine_trajectory", .label = "Refine trajectory",
               .type = T::Bool, .default_value = true, .stage = refine,
               .group = "Refinement", .advanced = false,
               .help = "offline and combined modes: refine the registered trajectory before the "
                       "dense cloud, the occupancy grid and the mesh are built (refine_method)"});
  t.push_back({.key = "refine_method", .label = "Refinement method", .type = T::Choice,
               .default_value = refinementMethodName(RF.method), .choices = {"pose_graph", "map"},
               .stage = refine, .group = "Refinement",
               .help = "map: each map scan registered again against the map of the other half "
                       "of the scans, 3 passes (the default); pose_graph: pairwise scan-to-scan "
                       "registrations with loop closures, optimised together (measured worse: "
                       "single scans are sparser targets than the map, docs/registration.md)"});
  t.push_back({.key = "refine_prior_sigma_m", .label = "Refinement position prior σ",
               .type = T::Double, .unit = "m",
               .default_value = RF.map_prior_sigma_m, .min = 0.0, .max = 10.0, .step = 0.01,
               .stage = refine, .group = "Refinement",
               .help = "map refinement: each pass keeps a scan's position within about this of "
                       "where it was, except where the structure pins it (0 = no prior; "
                       "docs/registration.md)"});
  t.push_back({.key = "refine_loop_radius_m", .label = "Loop closure radius",
               .type = T::Double, .unit = "m",
               .default_value = RF.loop_radius_m, .min = 0.5, .max = 200.0, .step = 0.5,
               .stage = refine, .group = "Refinement",
               .help = "loop closure candidates: map scans whose sensor positions are this "
                       "close and 8 s or more apart in time"});
  t.push_back({.key = "refine_loop_neighbours", .label = "Loop closures per scan",
               .type = T::Int, .default_value = RF.loop_neighbours,
               .min = 0, .max = 50, .step = 1, .stage = refine, .group = "Refinement",
               .help = "loop closures tried per map scan (the closest candidates)"});
}

// Dense cloud (Algorithm 2, line 6-7)
void addDenseRows(std::vector<ParamSpec>& t) {
  using T = ParamType;
  t.push_back({.key = "dense_max_range_m", .label = "Dense cloud maximum range",
               .type = T::Double, .unit = "m", .default_value = 100.0,
               .min = 1.0, .max = 1000.0, .step = 1.0, .stage = kStageDense, .group = "Dense cloud",
               .help = "raw returns farther than this are left out of dense.ply"});
}

// Occupancy (Algorithm 2 line 10, OctoMap)
void addOccupancyRows(std::vector<ParamSpec>& t) {
  using T = ParamType;
  const OccupancyParams O;
  const char* occ = kStageOccupancy;
  t.push_back({.key = "voxel_m", .label = "Voxel size",
               .type = T::Double, .unit = "m", .default_value = O.voxel_size_m,
               .min = 0.01, .max = 2.0, .step = 0.01, .stage = occ, .group = "Occupancy",
               .advanced = false,
               .help = "OctoMap voxel size v (the paper used 8 cm)", .aliases = {"--voxel"}});
  t.push_back({.key = "max_range_m", .label = "Maximum ray length",
               .type = T::Double, .unit = "m", .default_value = O.max_range_m,
               .min = 0.0, .max = 1000.0, .step = 1.0, .stage = occ, .group = "Occupancy",
               .help = "occupancy rays longer than this are truncated (0 = unlimited; the "
                       "registration's scan crop is max_scan_range_m)"});
  t.push_back({.key = "prob_hit", .label = "Hit probability",
               .type = T::Double, .default_value = O.prob_hit, .min = 0.5,
               .max = 1.0, .step = 0.01, .stage = occ, .group = "Occupancy",
               .help = "OctoMap hit probability"});
  t.push_back({.key = "prob_miss", .label = "Miss probability",
               .type = T::Double, .default_value = O.prob_miss, .min = 0.0,
               .max = 0.5, .step = 0.01, .stage = occ, .group = "Occupancy",
               .help = "OctoMap miss probability (OctoMap's default 0.4 erodes surfaces seen at "
                       "grazing angles, e.g. a deck's underside: 0.47 keeps a voxel occupied "
                       "until 7 rays passed through it per ray that ended in it; "
                       "docs/occupancy.md)"});
  t.push_back({.key = "grazing_clearance_voxels", .label = "Grazing clearance",
               .type = T::Double, .unit = "voxels",
               .default_value = O.grazing_clearance_voxels, .min = 0.0, .max = 10.0, .step = 0.25,
               .stage = occ, .group = "Occupancy",
               .help = "a ray meeting a surface at a grazing angle does not free the voxels "
                       "this close to it (the plane fitted to the dense cloud there): such rays "
                       "otherwise erase what they graze, e.g. a deck's underside seen from low "
                       "on the water; 0 = OctoMap's update (docs/occupancy.md)"});
  t.push_back({.key = "grazing_angle_deg", .label = "Grazing angle",
               .type = T::Double, .unit = "deg",
               .default_value = O.grazing_angle_deg, .min = 0.0, .max = 90.0, .step = 1.0,
               .stage = occ, .group = "Occupancy",
               .help = "rays meeting a surface plane at less than this angle are grazing "
                       "(grazing_clearance_voxels)"});
  t.push_back({.key = "clamp_min", .label = "Lower clamping probability",
               .type = T::Double, .default_value = O.clamp_min, .min = 0.0,
               .max = 0.5, .step = 0.01, .stage = occ, .group = "Occupancy",
               .help = "OctoMap lower clamping probability"});
  t.push_back({.key = "clamp_max", .label = "Upper clamping probability",
               .type = T::Double, .default_value = O.clamp_max, .min = 0.5,
               .max = 1.0, .step = 0.01, .stage = occ, .group = "Occupancy",
               .help = "OctoMap upper clamping probability"});
  t.push_back({.key = "occupancy_threshold", .label = "Occupancy threshold",
               .type = T::Double, .default_value = 0.5, .min = 0.0,
               .max = 1.0, .step = 0.01, .stage = kStageOccupancyExport, .group = "Occupancy",
               .advanced = false,
               .help = "occupied-probability threshold (high: clean, low: dense; Figs. 13-14)"});
}

// Mesh
void addMeshRows(std::vector<ParamSpec>& t) {
  using T = ParamType;
  const MeshParams M;
  const SurfaceVoxelParams SV;
  const char* mesh = kStageMesh;
  t.push_back({.key = "mesher", .label = "Mesher",
               .type = T::Choice, .default_value = mesherName(M.mesher),
               .choices = {"bpa", "poisson", "none"}, .stage = mesh, .group = "Mesh",
               .advanced = false,
               .help = "surface reconstruction: ball pivoting, screened Poisson, or none"});
  t.push_back({.key = "mesh_input", .label = "Mesher input",
               .type = T::Choice, .default_value = "occupied_voxels",
               .choices = {"occupied_voxels", "filtered_dense"}, .stage = mesh, .group = "Mesh",
               .help = "mesher input: occupied voxel centres (paper) or the occupancy-filtered "
                       "dense cloud"});
  t.push_back({.key = "mesh_min_cluster_voxels", .label = "Minimum cluster size",
               .type = T::Int, .default_value = static_cast<int>(SV.min_cluster_voxels), .min = 0,
               .max = 1000000, .step = 1, .stage = mesh, .group = "Mesh",
               .help = "occupied voxels in clusters of fewer voxels are left out of the mesher "
                       "input (sparse spurious returns, e.g. glints on the water); 0 = keep all"});
  t.push_back({.key = "mesh_cluster_reach_voxels", .label = "Cluster reach",
               .type = T::Int, .default_value = SV.cluster_reach_voxels, .min = 1,
               .max = 5, .step = 1, .stage = mesh, .group = "Mesh",
               .help = "two occupied voxels belong to one cluster when at most this many voxels "
                       "apart on every axis (1 = touching; 2-3 bridge the gaps of surfaces seen "
                       "at grazing angles)"});
  t.push_back({.key = "normal_neighbours", .label = "Normal neighbours",
               .type = T::Int, .default_value = M.normals.k_neighbours,
               .min = 3, .max = 200, .step = 1, .stage = mesh, .group = "Mesh",
               .help = "neighbours of the local PCA normal estimate"});
  t.push_back({.key = "bpa_radii_m", .label = "Ball-pivoting radii",
               .type = T::DoubleList, .unit = "m", .default_value = M.radii_m,
               .min = 0.001, .max = 10.0, .step = 0.01, .stage = mesh, .group = "Mesh",
               .help = "ball pivoting radii, smallest first"});
  t.push_back({.key = "poisson_depth", .label = "Poisson depth",
               .type = T::Int, .default_value = M.poisson.depth, .min = 4,
               .max = 14, .step = 1, .stage = mesh, .group = "Mesh",
               .help = "screened Poisson octree depth"});
  t.push_back({.key = "poisson_point_weight", .label = "Poisson point weight", .type = T::Double,
               .default_value = M.poisson.point_weight, .min = 0.0, .max = 100.0, .step = 0.5,
               .stage = mesh, .group = "Mesh",
               .help = "screened Poisson point (interpolation) weight"});
  t.push_back({.key = "poisson_trim_distance_m", .label = "Poisson trim distance",
               .type = T::Double, .unit = "m",
               .default_value = M.poisson.trim_distance_m, .min = 0.0, .max = 10.0, .step = 0.01,
               .stage = mesh, .group = "Mesh",
               .help = "drop Poisson vertices farther than this from every mesher input point "
                       "(0 = automatic: the larger of 2 octree leaves and voxel_m)"});
  t.push_back({.key = "poisson_trim_quantile", .label = "Poisson density trim", .type = T::Double,
               .default_value = M.poisson.density_trim_quantile, .min = 0.0, .max = 0.5,
               .step = 0.01, .stage = mesh, .group = "Mesh",
               .help = "drop Poisson vertices in the lowest density quantile"});
}

// Execution
void addExecutionRows(std::vector<ParamSpec>& t) {
  using T = ParamType;
  t.push_back({.key = "threads", .label = "Worker threads",
               .type = T::Int, .default_value = 0, .min = 0, .max = 256,
               .step = 1, .stage = kStageNone, .group = "Execution",
               .help = "worker threads (0 = all cores); does not change results"});
}

std::vector<ParamSpec> makeTable() {
  // A parameter that a core struct holds has its default written once, in that struct; its
  // row reads it from there (R.fine.icp.max_iterations), so the table, the CLI, the GUI, the
  // docs and a struct built without the table agree. tests/pipeline/test_stage_defaults.cpp
  // checks that each stage's xxxParamsFrom(ParameterSet()) gives back the struct's defaults.
  std::vector<ParamSpec> t;
  parameter_rows::addRegistrationRows(t);
  addTrackingRows(t);
  addRefinementRows(t);
  addDenseRows(t);
  addOccupancyRows(t);
  addMeshRows(t);
  parameter_rows::addSonarRows(t);
  addExecutionRows(t);
  return t;
}
// clang-format on
#pragma GCC diagnostic pop

}  // namespace

std::string ParamSpec::flag() const {
  std::string f = "--" + key;
  for (char& c : f)
    if (c == '_') c = '-';
  return f;
}

const std::vector<ParamSpec>& parameterTable() {
  static const std::vector<ParamSpec> table = makeTable();
  return table;
}

const ParamSpec* findParameterSpec(const std::string& key) {
  for (const auto& s : parameterTable())
    if (s.key == key) return &s;
  return nullptr;
}

const ParamSpec& parameterSpec(const std::string& key) {
  if (const ParamSpec* s = findParameterSpec(key)) return *s;
  throw UsageError("unknown parameter '" + key +
                   "' (waterline-cli reconstruct --help-params lists them)");
}

std::string paramTypeName(ParamType t) {
  switch (t) {
    case ParamType::Bool:
      return "bool";
    case ParamType::Int:
      return "int";
    case ParamType::Double:
      return "double";
    case ParamType::Choice:
      return "choice";
    case ParamType::Vec3:
      return "vec3";
    case ParamType::DoubleList:
      return "list";
    case ParamType::String:
      return "string";
  }
  return "?";
}

std::string paramRangeText(const ParamSpec& s) {
  std::ostringstream o;
  if (s.type == ParamType::Choice) {
    for (std::size_t i = 0; i < s.choices.size(); ++i) o << (i ? "|" : "") << s.choices[i];
    return o.str();
  }
  if (s.type == ParamType::Bool) return "true|false";
  if (s.type == ParamType::String) return "text";
  o << "[" << s.min << ", " << s.max << "]";
  if (!s.unit.empty()) o << " " << s.unit;
  return o.str();
}

std::string parameterTableMarkdown() {
  std::ostringstream o;
  o << "| key | label | flag | type | unit | default | range | step | invalidates | help |\n"
    << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : parameterTable()) {
    o << "| `" << s.key << "` | " << (s.advanced ? s.label : "**" + s.label + "**") << " | `"
      << s.flag() << "`";
    for (const auto& a : s.aliases) o << " (alias `" << a << "`)";
    o << " | " << paramTypeName(s.type) << " | " << s.unit << " | `" << s.default_value.dump()
      << "` | " << paramRangeText(s) << " | ";
    if (s.step > 0) o << s.step;
    o << " | " << s.stage << " | " << s.help << " |\n";
  }
  return o.str();
}

namespace {

// The pipeline's stages in execution order (default_stages.cpp) with their titles.
const std::vector<std::pair<std::string, std::string>>& stageTitles() {
  static const std::vector<std::pair<std::string, std::string>> titles = {
      {kStageRegistration, "Registration"},
      {kStageRefinement, "Refinement"},
      {kStageSonar, "Sonar"},
      {kStageDense, "Dense cloud"},
      {kStageOccupancy, "Occupancy fusion"},
      {kStageOccupancyExport, "Occupancy export"},
      {kStageMesh, "Mesh"},
      {kStageNone, "General"}};
  return titles;
}

}  // namespace

std::string stageLabel(const std::string& stage) {
  for (const auto& [name, title] : stageTitles())
    if (name == stage) return title;
  return stage;
}

std::vector<std::string> parameterStages() {
  std::vector<std::string> named;  // in table order
  for (const auto& s : parameterTable())
    if (std::find(named.begin(), named.end(), s.stage) == named.end()) named.push_back(s.stage);
  std::vector<std::string> out;
  for (const auto& [name, title] : stageTitles())
    if (name != kStageNone && std::find(named.begin(), named.end(), name) != named.end())
      out.push_back(name);
  for (const auto& n : named)  // a stage without a title yet: after the known ones
    if (n != kStageNone && std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
  if (std::find(named.begin(), named.end(), kStageNone) != named.end()) out.push_back(kStageNone);
  return out;
}

}  // namespace wl
