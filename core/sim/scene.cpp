#include "core/sim/scene.hpp"

#include <cmath>

#include "core/common/error.hpp"
#include "core/sim/mesh_builder.hpp"

namespace wl::sim {

Pose StructureMotion::at(double t_s, double water_level_m) const {
  Eigen::Vector3d xyz(start_xy_m.x() + drift_mps.x() * t_s + sway_x_m.at(t_s),
                      start_xy_m.y() + drift_mps.y() * t_s + sway_y_m.at(t_s), 0.0);
  Eigen::Vector3d rpy(0, 0, heading_deg + yaw_deg.at(t_s));
  if (floating) {
    xyz.z() = water_level_m + heave_m.at(t_s);
    rpy.x() = roll_deg.at(t_s);
    rpy.y() = pitch_deg.at(t_s);
  }
  return poseFromXyzRpyDeg(xyz, rpy);
}

nlohmann::json StructureMotion::toJson() const {
  return {{"floating", floating},
          {"start_xy_m", {start_xy_m.x(), start_xy_m.y()}},
          {"heading_deg", heading_deg},
          {"drift_mps", {drift_mps.x(), drift_mps.y()}}};
}

const std::vector<std::string>& sceneNames() {
  static const std::vector<std::string> names{"jetty", "platform", "boat"};
  return names;
}

CharacteristicLengths characteristicLengths(const TriangleMesh& mesh) {
  // Axis-aligned extents (structure frame) of the part above the waterline: the seed
  // paper measured its ratios on what the LiDAR sees (top views, Fig. 19).
  Bounds3f above;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    if (!mesh.face_submerged.empty() && mesh.face_submerged[f]) continue;
    for (int k = 0; k < 3; ++k) above.extend(mesh.vertices[mesh.faces[f][k]]);
  }
  CharacteristicLengths c;
  const Eigen::Vector3f size = above.size();
  c.L_m = size.x();
  c.W_m = size.y();
  c.D_m = above.valid() ? above.max.z() : 0.0;
  c.L_def = "extent along the structure x axis of the above-water part";
  c.W_def = "extent along the structure y axis of the above-water part";
  c.D_def = "height of the above-water part's highest point over the waterline split level";
  return c;
}

Scene sceneFromMesh(const std::string& name, const MeshBuilder& b, double waterline_split_m) {
  Scene s;
  s.name = name;
  s.mesh = b.mesh();
  s.reflectivity = b.reflectivity();
  s.waterline_split_m = waterline_split_m;
  return s;
}

Scene makeScene(const std::string& name, Rng& rng, double mean_water_level_m) {
  Rng scene_rng = rng.fork(0x5ce0e);
  Scene s;
  if (name == "jetty")
    s = makeJettyScene(scene_rng, mean_water_level_m);
  else if (name == "platform")
    s = makePlatformScene(scene_rng);
  else if (name == "boat")
    s = makeBoatScene(scene_rng);
  else
    throw UsageError("unknown scene '" + name + "' (expected jetty, platform or boat)");
  s.lengths = characteristicLengths(s.mesh);
  s.lengths.D_m -= s.waterline_split_m;
  return s;
}

TriangleMesh makeSeabed(double x0, double x1, double y0, double y1, double depth0_m,
                        double depth1_m, double cell_m, Rng& rng) {
  TriangleMesh m;
  const int nx = std::max(1, static_cast<int>(std::ceil((x1 - x0) / cell_m)));
  const int ny = std::max(1, static_cast<int>(std::ceil((y1 - y0) / cell_m)));
  const double kx = rng.uniform(0.3, 0.7), ky = rng.uniform(0.2, 0.5), ph = rng.uniform(0, 6.3);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const double x = x0 + (x1 - x0) * i / nx, y = y0 + (y1 - y0) * j / ny;
      const double depth = depth0_m + (depth1_m - depth0_m) * (x - x0) / (x1 - x0);
      const double ripple = 0.15 * std::sin(kx * x + ph) * std::cos(ky * y);
      m.vertices.emplace_back(static_cast<float>(x), static_cast<float>(y),
                              static_cast<float>(-depth + ripple));
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
      m.faces.emplace_back(a, b, d);
      m.faces.emplace_back(a, d, c);
    }
  m.face_submerged.assign(m.faces.size(), 1);
  return m;
}

}  // namespace wl::sim
