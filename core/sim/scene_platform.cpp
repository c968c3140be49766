// The floating platform scene (seed paper Fig. 17, mission 2): a deck on three
// pontoons with corner buoys, a small shed and a railing, drifting slowly and
// heaving, rolling and pitching with the waves. Structure frame: z = 0 the floating
// waterline, x along the pontoons.
#include <cmath>

#include "core/sim/mesh_builder.hpp"
#include "core/sim/scene.hpp"

namespace wl::sim {

Scene makePlatformScene(Rng& rng) {
  const double length = 12, width = 7, deck_top = 0.7, pontoon_r = 0.55;
  const float kWood = 0.45f, kPlastic = 0.6f, kBuoy = 0.85f, kSteel = 0.7f, kPaint = 0.65f;
  MeshBuilder b;
  b.addBox(at(0, 0, deck_top - 0.1), {length, width, 0.2}, kWood);
  // Pontoons: half submerged cylinders under the deck.
  for (double y : {-2.7, 0.0, 2.7})
    b.addCylinder({-length / 2 + 0.3, y, 0.0}, {length / 2 - 0.3, y, 0.0}, pontoon_r, 18, true,
                  kPlastic);
  // Cross beams connecting pontoons and deck.
  for (double x : {-4.5, 0.0, 4.5}) b.addBox(at(x, 0, 0.45), {0.3, width - 0.4, 0.3}, kSteel);
  // Corner buoys, slightly flattened by boat contact (the paper's Fig. 17(d) remark).
  for (double x : {-length / 2 - 0.3, length / 2 + 0.3})
    for (double y : {-width / 2, width / 2})
      b.addEllipsoid(at(x, y, 0.1), {0.55, 0.55, 0.42}, 10, 16, kBuoy);
  // A shed and a railing on one long side.
  b.addBox(at(-2.5, 1.2, deck_top + 1.1), {2.6, 2.2, 2.2}, kPaint);
  for (double x = -length / 2 + 0.3; x <= length / 2 - 0.2; x += 1.5)
    b.addBox(at(x, -width / 2 + 0.05, deck_top + 0.5), {0.06, 0.06, 1.0}, kSteel);
  b.addBox(at(0, -width / 2 + 0.05, deck_top + 1.0), {length - 0.6, 0.06, 0.06}, kSteel);
  b.splitAtWaterline(0.0);

  Scene s = sceneFromMesh("platform", b, 0.0);
  StructureMotion& m = s.motion;
  m.floating = true;
  m.heading_deg = rng.uniform(0, 360);
  const double drift_dir = rng.uniform(0, 2 * M_PI), drift_speed = rng.uniform(0.08, 0.15);
  m.drift_mps = drift_speed * Eigen::Vector2d(std::cos(drift_dir), std::sin(drift_dir));
  m.sway_x_m = Sinusoids::random(rng, 2, 0.3, 20, 40);
  m.sway_y_m = Sinusoids::random(rng, 2, 0.3, 20, 40);
  m.yaw_deg = Sinusoids::random(rng, 2, 2.0, 15, 35);
  m.heave_m = Sinusoids::random(rng, 4, 0.08, 3, 8);
  m.roll_deg = Sinusoids::random(rng, 4, 1.5, 3, 8);
  m.pitch_deg = Sinusoids::random(rng, 4, 1.0, 3, 9);
  s.seabed = makeSeabed(-80, 80, -80, 80, 11.0, 13.0, 2.5, rng);
  s.path_xy_m = {{-8, 7.5}, {8, 7.5}, {11.5, 0}, {8, -7.5}, {-8, -7.5}, {-11.5, 0},
                 {-9, 11},  {9, 11},  {15, 0},   {9, -11},  {-9, -11},  {-15, 0}};
  s.speed_mps = 1.0;
  s.parameters = {{"deck_length_m", length},
                  {"deck_width_m", width},
                  {"deck_top_m", deck_top},
                  {"pontoon_radius_m", pontoon_r},
                  {"drift_speed_mps", drift_speed}};
  return s;
}

}  // namespace wl::sim
