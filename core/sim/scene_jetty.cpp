// The fixed jetty scene, after the seed paper's Pulau Hantu jetty (Sec. 5, Figs. 12-19):
// a 40 x 8 m deck 2 m above mean water, railing, rows of round pillars down to a
// sloping sea bed 5-8 m deep, two large fender buoys and a small floating platform
// moored off the seaward end (Fig. 17), reached by a gangway.
#include <cmath>

#include "core/sim/mesh_builder.hpp"
#include "core/sim/scene.hpp"

namespace wl::sim {

Scene makeJettyScene(Rng& rng, double wl_m) {
  // Dimensions (structure frame: x along the jetty, shore end at x = -20, z up,
  // z = 0 the mean tide level).
  const double length = 40, width = 8, deck_top = 2.0, deck_thick = 0.35;
  const double depth_shore = 5.0, depth_sea = 8.0;  // sea bed below mean tide
  const double pillar_r = 0.25, pillar_spacing = 4.0, pillar_y = 3.3;
  const double x0 = -length / 2, x1 = length / 2;
  auto seabedDepth = [&](double x) {
    return depth_shore + (depth_sea - depth_shore) * (x - x0) / (x1 - x0);
  };
  const float kConcrete = 0.55f, kWood = 0.45f, kSteel = 0.7f, kBuoy = 0.85f, kPlastic = 0.6f;

  MeshBuilder b;
  // Deck slab and transverse beams under each pillar row.
  b.addBox(at(0, 0, deck_top - deck_thick / 2), {length, width, deck_thick}, kWood);
  for (double x = x0 + 2; x < x1; x += pillar_spacing) {
    b.addBox(at(x, 0, deck_top - deck_thick - 0.25), {0.4, width - 0.2, 0.5}, kConcrete);
    for (double y : {-pillar_y, 0.0, pillar_y}) {
      const double bottom = -seabedDepth(x) - 0.3;  // into the sea bed
      b.addCylinder({x, y, bottom}, {x, y, deck_top - deck_thick - 0.5}, pillar_r, 16, false,
                    kConcrete);
    }
  }
  // Railing along both long edges: posts every 2 m, top and middle rails.
  for (double y : {-width / 2 + 0.05, width / 2 - 0.05}) {
    for (double x = x0 + 0.5; x <= x1 - 0.4; x += 2.0)
      b.addBox(at(x, y, deck_top + 0.5), {0.06, 0.06, 1.0}, kSteel);
    b.addBox(at(0, y, deck_top + 1.0), {length - 0.8, 0.06, 0.06}, kSteel);
    b.addBox(at(0, y, deck_top + 0.5), {length - 0.8, 0.05, 0.05}, kSteel);
  }
  // Two lamp posts near the seaward end.
  for (double y : {-width / 2 + 0.4, width / 2 - 0.4})
    b.addCylinder({x1 - 3, y, deck_top}, {x1 - 3, y, deck_top + 3.5}, 0.08, 8, true, kSteel);
  // Two large fender buoys on the south side, floating (Fig. 16, below right).
  const double buoy_r = 0.7;
  for (double x : {-6.0, 8.0})
    b.addEllipsoid(at(x, -width / 2 - buoy_r, wl_m + 0.25), {buoy_r, buoy_r, buoy_r}, 12, 20,
                   kBuoy);
  // Floating platform moored off the seaward end (Fig. 17): deck on two pontoons,
  // a flattened support buoy at one corner, a gangway from the jetty.
  const double px0 = x1 + 3.0, plen = 6.0, pwid = 6.0, pdeck = wl_m + 0.6;
  b.addBox(at(px0 + plen / 2, 0, pdeck - 0.1), {plen, pwid, 0.2}, kWood);
  for (double y : {-2.2, 2.2})
    b.addCylinder({px0 + 0.2, y, wl_m - 0.05}, {px0 + plen - 0.2, y, wl_m - 0.05}, 0.45, 16, true,
                  kPlastic);
  b.addEllipsoid(at(px0 + plen + 0.4, pwid / 2 - 0.3, wl_m + 0.1), {0.6, 0.6, 0.4}, 10, 16, kBuoy);
  {
    // Gangway from the deck edge down to the platform deck.
    const Eigen::Vector3d a(x1, 0, deck_top), c(px0 + 0.6, 0, pdeck);
    Eigen::Isometry3d g = at(0.5 * (a.x() + c.x()), 0, 0.5 * (a.z() + c.z()));
    const double tilt = std::atan2(a.z() - c.z(), c.x() - a.x());
    g.rotate(Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()));
    b.addBox(g, {(c - a).norm(), 1.2, 0.08}, kSteel);
  }
  b.splitAtWaterline(wl_m);

  Scene s = sceneFromMesh("jetty", b, wl_m);
  s.motion.floating = false;  // structure frame = world frame
  s.seabed = makeSeabed(-70, 80, -50, 50, depth_shore - (depth_sea - depth_shore) * 50 / length,
                        depth_sea + (depth_sea - depth_shore) * 60 / length, 2.0, rng);
  // Clockwise around the jetty (structure to starboard, where the sonar looks): first a
  // close loop ~7 m from the deck edge, then a wide loop ~12 m out.
  s.path_xy_m = {{-20, 7},  {32, 7},  {36.5, 0}, {32, -7},  {-20, -7},  {-25, 0},
                 {-21, 12}, {36, 12}, {42, 0},   {36, -12}, {-21, -12}, {-27, 0}};
  s.speed_mps = 1.1;  // ~200 m in 3 minutes (seed paper, Pulau Hantu mission 1)
  s.parameters = {{"deck_length_m", length},
                  {"deck_width_m", width},
                  {"deck_top_m", deck_top},
                  {"pillar_radius_m", pillar_r},
                  {"pillar_spacing_m", pillar_spacing},
                  {"seabed_depth_shore_m", depth_shore},
                  {"seabed_depth_sea_m", depth_sea},
                  {"fender_buoy_radius_m", buoy_r},
                  {"platform_size_m", {plen, pwid}}};
  return s;
}

}  // namespace wl::sim
