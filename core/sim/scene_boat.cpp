// The boat scene (seed paper Sec. 5, Selat Pauh, Fig. 11): a 10 m hull lofted from
// cross sections, with a cabin and a mast, moving slowly ahead and drifting with the
// current while it heaves and rolls. Structure frame: x towards the bow, z = 0 the
// floating waterline.
#include <cmath>

#include "core/sim/mesh_builder.hpp"
#include "core/sim/scene.hpp"

namespace wl::sim {

namespace {

// One closed hull cross section at station x: port side down from the sheer, a
// rounded bottom (superellipse) to starboard, up the starboard side and across the deck.
std::vector<Eigen::Vector3d> hullSection(double x, double half_beam, double draft,
                                         double freeboard) {
  std::vector<Eigen::Vector3d> ring;
  const int side_n = 4, bottom_n = 14, deck_n = 6;
  for (int i = 0; i < side_n; ++i)
    ring.emplace_back(x, half_beam, freeboard * (1.0 - static_cast<double>(i) / side_n));
  for (int i = 0; i <= bottom_n; ++i) {
    const double th = -M_PI * i / bottom_n;  // 0 .. -pi
    const double c = std::cos(th), s = std::sin(th);
    // Exponent 0.6 gives a firm bilge (between a V and a box).
    ring.emplace_back(x, half_beam * std::copysign(std::pow(std::abs(c), 0.6), c),
                      -draft * std::pow(std::abs(s), 0.8));
  }
  for (int i = 1; i <= side_n; ++i)
    ring.emplace_back(x, -half_beam, freeboard * static_cast<double>(i) / side_n);
  for (int i = 1; i < deck_n; ++i)
    ring.emplace_back(x, -half_beam + 2.0 * half_beam * i / deck_n, freeboard);
  return ring;
}
}  // namespace

Scene makeBoatScene(Rng& rng) {
  const double length = rng.uniform(9.0, 11.0), beam = 3.2, draft = 0.9, freeboard = 1.3;
  const float kHull = 0.7f, kCabin = 0.6f, kSteel = 0.7f;
  MeshBuilder b;
  std::vector<std::vector<Eigen::Vector3d>> rings;
  const int stations = 24;
  for (int k = 0; k <= stations; ++k) {
    const double u = static_cast<double>(k) / stations;  // 0 transom .. 1 bow
    const double x = -length / 2 + u * length;
    // Full body aft of 55 %, elliptic taper to a fine bow; transom slightly narrower.
    double hb = 0.5 * beam *
                (u < 0.55 ? 0.9 + 0.1 * std::sin(M_PI / 2 * u / 0.55)
                          : std::sqrt(std::max(0.0, 1 - std::pow((u - 0.55) / 0.45, 2))));
    hb = std::max(hb, 0.04);
    const double dr = draft * (u < 0.6 ? 0.75 + 0.25 * u / 0.6 : 1.0 - 0.7 * (u - 0.6) / 0.4);
    const double fb = freeboard + 0.5 * std::pow(u, 3);  // sheer rises to the bow
    rings.push_back(hullSection(x, hb, dr, fb));
  }
  b.addLoft(rings, kHull);
  // Cabin, wheelhouse roof and a mast.
  const double cabin_x = -0.12 * length;
  b.addBox(at(cabin_x, 0, freeboard + 0.9), {0.32 * length, 2.2, 1.8}, kCabin);
  b.addBox(at(cabin_x, 0, freeboard + 1.85), {0.34 * length, 2.4, 0.1}, kCabin);
  b.addCylinder({cabin_x + 0.5, 0, freeboard + 1.9}, {cabin_x + 0.5, 0, freeboard + 4.4}, 0.06, 8,
                true, kSteel);
  b.splitAtWaterline(0.0);

  Scene s = sceneFromMesh("boat", b, 0.0);
  StructureMotion& m = s.motion;
  m.floating = true;
  m.heading_deg = rng.uniform(0, 360);
  const double h = m.heading_deg * M_PI / 180, ahead_mps = rng.uniform(0.2, 0.35);
  const double drift_dir = rng.uniform(0, 2 * M_PI), drift_mps = rng.uniform(0.1, 0.2);
  m.drift_mps = ahead_mps * Eigen::Vector2d(std::cos(h), std::sin(h)) +
                drift_mps * Eigen::Vector2d(std::cos(drift_dir), std::sin(drift_dir));
  m.sway_x_m = Sinusoids::random(rng, 2, 0.2, 15, 30);
  m.sway_y_m = Sinusoids::random(rng, 2, 0.2, 15, 30);
  m.yaw_deg = Sinusoids::random(rng, 2, 3.0, 12, 30);
  m.heave_m = Sinusoids::random(rng, 4, 0.12, 3, 7);
  m.roll_deg = Sinusoids::random(rng, 4, 3.0, 3, 7);
  m.pitch_deg = Sinusoids::random(rng, 4, 1.5, 3, 8);
  s.seabed = makeSeabed(-120, 120, -120, 120, 12.0, 15.0, 3.0, rng);
  const double a = 0.5 * length;
  s.path_xy_m = {{-a, 6.5}, {a, 6.5}, {a + 6.5, 0}, {a, -6.5}, {-a, -6.5}, {-a - 6.5, 0},
                 {-a, 9.5}, {a, 9.5}, {a + 9.5, 0}, {a, -9.5}, {-a, -9.5}, {-a - 9.5, 0}};
  s.speed_mps = 1.0;
  s.parameters = {{"hull_length_m", length},
                  {"beam_m", beam},
                  {"draft_m", draft},
                  {"freeboard_m", freeboard},
                  {"speed_ahead_mps", ahead_mps},
                  {"drift_mps", drift_mps}};
  return s;
}

}  // namespace wl::sim
