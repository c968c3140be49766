#pragma once
// A simulated scene: the structure as a triangle mesh in its own structure frame
// (z up, z = 0 the water level at mean tide for the fixed jetty, the floating
// waterline for platform and boat), per-face reflectivity and `submerged` flag, the
// structure's motion (structure frame -> world), the sea bed (world frame, a sonar
// target only) and the vehicle's planned path around the structure.
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/geometry/mesh.hpp"
#include "core/geometry/pose.hpp"
#include "core/sim/rng.hpp"
#include "core/sim/sea_state.hpp"

namespace wl::sim {

// Pose of a floating or fixed structure in the world over time.
struct StructureMotion {
  bool floating = false;  // follows the water level and waves
  Eigen::Vector2d start_xy_m = Eigen::Vector2d::Zero();
  double heading_deg = 0;
  Eigen::Vector2d drift_mps = Eigen::Vector2d::Zero();  // slow drift / forward motion
  Sinusoids sway_x_m, sway_y_m, yaw_deg, heave_m, roll_deg, pitch_deg;
  // T_world_structure(t); water_level_m is the world water level at t.
  Pose at(double t_s, double water_level_m) const;
  nlohmann::json toJson() const;
};

// Characteristic lengths of the structure (seed paper, Sec. 5 "Results Validation":
// dimensionless ratios L/W and L/D); definitions per scene in docs/sim.md.
struct CharacteristicLengths {
  double L_m = 0, W_m = 0, D_m = 0;
  std::string L_def, W_def, D_def;
};

struct Scene {
  std::string name;
  TriangleMesh mesh;                // structure frame; face_submerged set
  std::vector<float> reflectivity;  // per face, LiDAR reflectivity 0..1
  TriangleMesh seabed;              // world frame
  StructureMotion motion;
  CharacteristicLengths lengths;
  // Planned path: closed polyline in the structure frame (x, y), driven clockwise so
  // the starboard-side sonar looks at the structure; speed over ground.
  std::vector<Eigen::Vector2d> path_xy_m;
  double speed_mps = 1.1;
  double waterline_split_m = 0;  // structure-frame z where faces were split
  nlohmann::json parameters;     // dimensions, for truth.json
};

class MeshBuilder;
// A scene named `name` holding the builder's mesh (split at waterline_split_m) and face
// reflectivities; the scene builders fill in the rest.
Scene sceneFromMesh(const std::string& name, const MeshBuilder& b, double waterline_split_m);

// Builds "jetty", "platform" or "boat" (throws UsageError otherwise). The mean water
// level over the mission (structure frame) is where faces are split into above/below.
Scene makeScene(const std::string& name, Rng& rng, double mean_water_level_m);
const std::vector<std::string>& sceneNames();
// L, W, D of a mesh with face_submerged (definitions in docs/sim.md); D measured from z = 0.
CharacteristicLengths characteristicLengths(const TriangleMesh& mesh);

// Scene builders (one file each).
Scene makeJettyScene(Rng& rng, double mean_water_level_m);
Scene makePlatformScene(Rng& rng);
Scene makeBoatScene(Rng& rng);

// A flat-ish sea bed grid (world frame) over [x0,x1] x [y0,y1] at depth
// depth(x) varying linearly from depth0_m at x0 to depth1_m at x1, with gentle ripples.
TriangleMesh makeSeabed(double x0, double x1, double y0, double y1, double depth0_m,
                        double depth1_m, double cell_m, Rng& rng);

}  // namespace wl::sim
