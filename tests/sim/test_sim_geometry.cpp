// Geometry of the simulator against analytic answers: primitives (volumes, outward
// orientation), the waterline split, Embree ranges, the LiDAR's range noise and
// inverted field of view, the water surface, the sonar's echo / noise floor, and the
// exact hit points behind truth/observed.ply with their 5 cm thinning.
#include <QtTest/QtTest>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>

#include "core/io/ply.hpp"
#include "core/sim/lidar_model.hpp"
#include "core/sim/mesh_builder.hpp"
#include "core/sim/observed_surface.hpp"
#include "core/sim/ray_caster.hpp"
#include "core/sim/simulator.hpp"
#include "core/sim/sonar_model.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;
using namespace wl::sim;

namespace {
double signedVolume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& f : m.faces)
    v += m.vertices[f[0]].cast<double>().dot(
        m.vertices[f[1]].cast<double>().cross(m.vertices[f[2]].cast<double>()));
  return v / 6.0;
}
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
namespace fs = std::filesystem;
}  // namespace

class TestSimGeometry : public QObject {
  Q_OBJECT
 private slots:
  void primitivesAreClosedAndOutward() {
    MeshBuilder box;
    box.addBox(at(1, 2, 3), {2, 3, 4}, 0.5f);
    QCOMPARE(box.mesh().faceCount(), std::size_t(12));
    QVERIFY(std::abs(signedVolume(box.mesh()) - 24.0) < 1e-5);  // exact for a box
    MeshBuilder cyl;
    cyl.addCylinder({0, 0, -1}, {0, 0, 2}, 0.5, 32, true, 0.5f);
    // An inscribed 32-gon prism: (n/2) sin(2 pi / n) r^2 h.
    const double prism = 16 * std::sin(2 * M_PI / 32) * 0.25 * 3;
    QVERIFY(std::abs(signedVolume(cyl.mesh()) - prism) < 1e-4);
    MeshBuilder sph;
    sph.addEllipsoid(at(0, 0, 0), {1, 1, 1}, 24, 48, 0.5f);
    // A fine tessellation is within 1.5 % of 4/3 pi (inscribed, so slightly below).
    const double v = signedVolume(sph.mesh());
    QVERIFY(v > 0.985 * 4.0 / 3.0 * M_PI && v < 4.0 / 3.0 * M_PI);
    MeshBuilder loft;  // a square tube capped at both ends = a box
    std::vector<std::vector<Eigen::Vector3d>> rings;
    for (double x : {0.0, 1.0, 3.0})
      rings.push_back({{x, -1, -1}, {x, -1, 1}, {x, 1, 1}, {x, 1, -1}});  // either direction works
    loft.addLoft(rings, 0.5f);
    QVERIFY(std::abs(signedVolume(loft.mesh()) - 12.0) < 1e-5);
  }

  void waterlineSplitKeepsAreaAndFlagsSides() {
    MeshBuilder b;
    b.addCylinder({0, 0, -2}, {0, 0, 1.5}, 0.4, 16, true, 0.5f);
    b.addEllipsoid(at(3, 0, 0.3), {0.7, 0.7, 0.7}, 12, 20, 0.5f);
    const double area_before = b.mesh().area(), volume_before = signedVolume(b.mesh());
    b.splitAtWaterline(0.1);
    const TriangleMesh& m = b.mesh();
    QVERIFY(std::abs(m.area() - area_before) < 1e-3 * area_before);
    QVERIFY(std::abs(signedVolume(m) - volume_before) < 1e-4 * std::abs(volume_before));
    QCOMPARE(m.face_submerged.size(), m.faces.size());
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
      float zmin = 1e9f, zmax = -1e9f;
      for (int k = 0; k < 3; ++k) {
        zmin = std::min(zmin, m.vertices[m.faces[f][k]].z());
        zmax = std::max(zmax, m.vertices[m.faces[f][k]].z());
      }
      // No face straddles the plane (float tolerance of the cut vertices).
      QVERIFY(zmin >= 0.1f - 1e-5f || zmax <= 0.1f + 1e-5f);
      QCOMPARE(m.face_submerged[f] == 1, zmax <= 0.1f + 1e-5f && zmin < 0.1f - 1e-5f);
    }
  }

  void embreeRangeIsAnalytic() {
    MeshBuilder b;
    b.addBox(at(10, 0, 0), {2, 4, 4}, 0.5f);  // front face at x = 9
    RayCaster rc(b.mesh());
    for (double a : {0.0, 0.2, -0.15}) {  // all within the face (|y| < 2)
      const Eigen::Vector3f d(std::cos(a), std::sin(a), 0);
      const RayHit h = rc.castOne({0, 0, 0}, d, 100);
      QVERIFY(h.hit());
      QVERIFY(std::abs(h.t - 9.0 / std::cos(a)) < 1e-4);
      QVERIFY(std::abs(h.normal.x() + 1.0f) < 1e-5f);  // outward normal of the front face
    }
    QVERIFY(!rc.castOne({0, 0, 0}, {0, 0, 1}, 100).hit());
    // The 16-wide packet path gives the same hits as single rays.
    Eigen::Vector3f o[16], d[16];
    RayHit h16[16];
    for (int i = 0; i < 16; ++i) {
      o[i] = Eigen::Vector3f::Zero();
      d[i] = Eigen::Vector3f(1, 0.02f * (i - 8), 0.01f * i).normalized();
    }
    rc.castPacket16(o, d, 13, 100, h16);
    for (int i = 0; i < 16; ++i) {
      const RayHit h1 = rc.castOne(o[i], d[i], 100);
      if (i >= 13) {
        QVERIFY(!h16[i].hit());
        continue;
      }
      QVERIFY(h1.hit() && h16[i].hit());
      QVERIFY(std::abs(h1.t - h16[i].t) < 1e-5f);
    }
  }

  void lidarRangeNoiseOnAWall() {
    // Sensor at the origin, a wall x = 12 m; water far below. Ranges along x are the
    // wall distance plus 2 cm Gaussian noise projected on x (|cos| ~ 1 near the centre).
    MeshBuilder b;
    b.addBox(at(12.5, 0, 0), {1, 40, 40}, 0.6f);
    RayCaster rc(b.mesh());
    LidarSpec spec;
    spec.azimuth_steps = 720;
    WaterPlane water;
    water.offset = 50;  // surface 50 m below the sensor
    LidarScanStats st;
    const PointCloud c =
        simulateLidarScan(rc, b.reflectivity(), spec, Pose::Identity(), water, 7, 0, &st);
    QVERIFY(c.size() > 1000);
    QCOMPARE(st.rays, std::size_t(720 * 64));
    std::vector<double> r;
    for (std::size_t i = 0; i < c.size(); ++i) {
      const Eigen::Vector3f& p = c.points[i];
      if (std::abs(p.y()) > 2 || std::abs(p.z()) > 2) continue;
      // Range error along the ray: |p| - true range to the plane x = 12.
      r.push_back(p.norm() - 12.0 * p.norm() / p.x());
    }
    QVERIFY(r.size() > 100);
    const double mean = std::accumulate(r.begin(), r.end(), 0.0) / r.size();
    double var = 0;
    for (double e : r) var += (e - mean) * (e - mean);
    const double sd = std::sqrt(var / (r.size() - 1));
    // Unbiased (|mean| < 3 sigma / sqrt(n) ~ 0.005) and sigma within 20 % of 2 cm.
    QVERIFY2(std::abs(mean) < 0.006, qPrintable(QString::number(mean)));
    QVERIFY2(sd > 0.016 && sd < 0.024, qPrintable(QString::number(sd)));
    for (float i : c.intensity) QVERIFY(i > 0 && i <= 1);
  }

  // Exact hits: one per structure return, in the structure frame (not the sensor's),
  // on the wall x = 12 to float rounding (1e-5 m at 12 m), while the returned points
  // carry the 2 cm range noise in the sensor frame 1.5 m behind.
  void exactHitsOnAWall() {
    MeshBuilder b;
    b.addBox(at(12.5, 0, 0), {1, 40, 40}, 0.6f);
    RayCaster rc(b.mesh());
    LidarSpec spec;
    spec.azimuth_steps = 360;
    WaterPlane water;
    water.offset = 50;
    std::vector<Eigen::Vector3f> exact;
    const Pose T = poseFromXyzRpyDeg({1.5, 0.5, 0.2}, {0, 0, 10});
    const PointCloud c =
        simulateLidarScan(rc, b.reflectivity(), spec, T, water, 7, 0, nullptr, &exact);
    QVERIFY(c.size() > 500);
    QCOMPARE(exact.size(), c.size());  // no water within reach: every return is structure
    double worst_exact = 0, worst_noisy = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      worst_exact = std::max(worst_exact, std::abs(double(exact[i].x()) - 12.0));
      worst_noisy = std::max(worst_noisy, std::abs((T * c.points[i].cast<double>()).x() - 12.0));
    }
    QVERIFY2(worst_exact < 1e-4, qPrintable(QString::number(worst_exact)));
    QVERIFY(worst_noisy > 0.02);  // the written points do carry noise
  }

  // First hit per 5 cm cube, floor() cells (so -0.01 and 0.01 differ), file order kept,
  // and the PLY reads back with x y z and source.
  void observedThinning() {
    ObservedSurface o;
    QVERIFY(o.add({0.01f, 0.01f, 0.01f}, PointSource::Lidar));
    QVERIFY(!o.add({0.04f, 0.02f, 0.049f}, PointSource::Sonar));  // same cube
    QVERIFY(o.add({-0.01f, 0.01f, 0.01f}, PointSource::Sonar));   // x cell -1
    QVERIFY(o.add({0.01f, 0.06f, 0.01f}, PointSource::Lidar));
    QVERIFY(!o.add({0.02f, 0.07f, 0.03f}, PointSource::Sonar));
    for (int i = 0; i < 200000; ++i)  // cube centres; grows the table, earlier cells stay known
      o.add({0.05f * (float(i % 400) + 0.5f) + 10, 0.05f * (float(i / 400) + 0.5f), 3.01f},
            PointSource::Lidar);
    QVERIFY(!o.add({0.03f, 0.03f, 0.03f}, PointSource::Lidar));
    QCOMPARE(o.size(), std::size_t(3 + 200000));
    const fs::path file = test::scratchDir("sim_observed_thinning") / "observed.ply";
    o.write(file);
    const PointCloud back = readPlyCloud(file);
    QCOMPARE(back.size(), o.size());
    QVERIFY(back.points[1] == Eigen::Vector3f(-0.01f, 0.01f, 0.01f));
    QCOMPARE(back.source[1], std::uint8_t(1));
    QCOMPARE(back.source[2], std::uint8_t(0));
    ObservedSurface empty;
    empty.write(file);
    QVERIFY(slurp(file).find("property uchar source") != std::string::npos);
  }

  void invertedMountFieldOfView() {
    // Inside a closed box every ray returns; elevations span the HDL-64E's +2 .. -24.8
    // in the sensor frame and, with the upside-down mount, -2 .. +24.8 on the vehicle.
    MeshBuilder b;
    b.addBox(at(0, 0, 0), {60, 60, 60}, 0.5f);
    RayCaster rc(b.mesh());
    LidarSpec spec;
    spec.azimuth_steps = 360;
    spec.range_noise_m = 0;
    WaterPlane water;
    water.offset = 100;
    const PointCloud c =
        simulateLidarScan(rc, b.reflectivity(), spec, Pose::Identity(), water, 1, 0);
    QCOMPARE(c.size(), std::size_t(360 * 64));
    const Eigen::Matrix3d R_vl = Rig::standard().T_vehicle_lidar.linear();
    double s_min = 90, s_max = -90, v_min = 90, v_max = -90;
    for (const auto& p : c.points) {
      const double es = std::asin(p.z() / p.norm()) * 180 / M_PI;
      const Eigen::Vector3d pv = R_vl * p.cast<double>();
      const double ev = std::asin(pv.z() / pv.norm()) * 180 / M_PI;
      s_min = std::min(s_min, es), s_max = std::max(s_max, es);
      v_min = std::min(v_min, ev), v_max = std::max(v_max, ev);
    }
    QVERIFY(std::abs(s_min + 24.8) < 0.01 && std::abs(s_max - 2.0) < 0.01);
    QVERIFY(std::abs(v_min + 2.0) < 0.01 && std::abs(v_max - 24.8) < 0.01);
  }

  void waterHidesSubmergedGeometry() {
    // A box entirely below the water: LiDAR rays reach the water first, so only sparse
    // spurious surface returns remain (rate spurious_water_prob, within 30 m).
    MeshBuilder b;
    b.addBox(at(0, 0, -3), {40, 40, 2}, 0.5f);
    RayCaster rc(b.mesh());
    LidarSpec spec;
    spec.azimuth_steps = 2000;
    WaterPlane water;  // sensor 1.1 m above the surface z = 0
    const Pose T = poseFromXyzRpyDeg({0, 0, 1.1}, {180, 0, 0});
    LidarScanStats st;
    const PointCloud c = simulateLidarScan(rc, b.reflectivity(), spec, T, water, 3, 0, &st);
    QCOMPARE(st.returns, st.spurious);
    // Inverted, the lasers look from -2 to +24.8 degrees: only the -2 .. 0 band meets
    // the water (within 30 m for elevations below -2.1 deg: none), so almost nothing.
    QVERIFY(st.returns < 0.001 * st.rays);
    // Upright, the downward lasers meet the water within 30 m: spurious rate ~0.2 %.
    LidarScanStats st2;
    simulateLidarScan(rc, b.reflectivity(), spec, poseFromXyzRpyDeg({0, 0, 1.1}, {0, 0, 0}), water,
                      3, 0, &st2);
    QCOMPARE(st2.returns, st2.spurious);
    QVERIFY(st2.returns > 0.0005 * st2.rays && st2.returns < 0.003 * st2.rays);
  }

  void sonarEchoAboveFloorBackgroundBelow() {
    // A wall 5 m in front of the sonar, across the whole fan.
    MeshBuilder b;
    b.addBox(at(5.5, 0, 0), {1, 20, 20}, 0.5f);
    RayCaster rc(b.mesh());
    SonarModel m;
    SonarTargets tg;
    tg.structure = &rc;
    tg.water_level_m = 100;
    const SonarPing ping = simulateSonarPing(m, tg, 5, 0);
    const SonarPing bg = sonarBackground(m, 5);
    QCOMPARE(ping.bins, m.range_bins);
    QCOMPARE(ping.beams, 256);
    // Echo in the bins at r = 5 / cos(phi) for the central beams; mean over them > 150.
    double echo = 0, floor_bg = 0;
    int n = 0;
    for (int beam = 100; beam < 156; ++beam) {
      const double r = 5.0 / std::cos(m.beamAngleDeg(beam) * M_PI / 180);
      const int bin =
          static_cast<int>((r - m.range_min_m) / (m.range_max_m - m.range_min_m) * m.range_bins);
      echo += ping.at(bin, beam);
      floor_bg += bg.at(bin, beam);
      ++n;
    }
    QVERIFY2(echo / n > 150, qPrintable(QString::number(echo / n)));
    // Background: Rayleigh noise with scale noiseScale (mean 1.25 x scale ~ 20 here).
    QVERIFY2(floor_bg / n < 40, qPrintable(QString::number(floor_bg / n)));
    // The background's most frequent value per region tracks the noise model's
    // scale: near-field ring-down is brighter than mid range.
    // The background's noise level per region tracks the noise model: Rayleigh noise
    // has median 1.177 x its scale; the near-field ring-down is brighter than mid range.
    auto median = [&](int r0, int r1) {
      std::vector<int> v;
      for (int r = r0; r < r1; ++r)
        for (int beam = 64; beam < 192; ++beam) v.push_back(bg.at(r, beam));
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      return static_cast<double>(v[v.size() / 2]);
    };
    const double near_med = median(0, 10), mid_med = median(120, 220);
    QVERIFY2(near_med > 2 * mid_med, qPrintable(QString("%1 %2").arg(near_med).arg(mid_med)));
    // 12800 samples: the median is within 5 % (plus 1 level of quantisation).
    const double expect = 1.177 * m.noiseScale(m.binRange(170), 128);
    QVERIFY2(std::abs(mid_med - expect) < 0.05 * expect + 1,
             qPrintable(QString("%1 %2").arg(mid_med).arg(expect)));
    // Beyond the wall (r > 7 m) nothing: the echo image is at the noise floor there.
    double beyond = 0;
    for (int beam = 100; beam < 156; ++beam) beyond += ping.at(330, beam);
    QVERIFY(beyond / 56 < 40);
  }

  // The effects that make simulated pings as hard as real ones (docs/sim.md "Sonar"):
  // the echo lasts the pulse length behind its leading edge, side lobes spread it over
  // neighbouring beams, the water surface returns a ghost of the structure beyond the
  // surface's range, and the per-beam truth holds direct echoes only.
  void sonarPulseSidelobesGhostAndTruth() {
    // Sonar 1 m deep looking along x with the fan vertical; a wall at x = 4 m that
    // continues above the water. Beams steeper than atan(1/4) = 14 degrees reach the
    // surface first and, bounced, the wall: a ghost at the unfolded range 4 / cos(phi).
    MeshBuilder b;
    b.addBox(at(4.25, 0, -2), {0.5, 20, 8}, 0.5f);
    RayCaster rc(b.mesh());
    SonarTargets tg;
    tg.structure = &rc;
    tg.T_world_sonar = at(0, 0, -1);
    tg.T_structure_sonar = tg.T_world_sonar;
    tg.water_level_m = 0;
    SonarModel m;
    SonarPingStats st;
    SonarBeamTruth truth;
    const SonarPing ping = simulateSonarPing(m, tg, 9, 0, &st, nullptr, &truth);
    const double bin_m = (m.range_max_m - m.range_min_m) / m.range_bins;
    auto binOf = [&](double r) { return static_cast<int>((r - m.range_min_m) / bin_m); };
    int direct = 0, ghosts = 0;
    double ghost_echo = 0, ghost_floor = 0;
    for (int beam = 0; beam < m.beams; ++beam) {
      const double phi = m.beamAngleDeg(beam) * M_PI / 180;
      const double r = 4.0 / std::cos(phi);
      if (phi < 0.2) {  // direct: truth is the leading edge within the beam's spread
        QVERIFY2(std::abs(truth.structure_m[beam] - r) < 0.03,
                 qPrintable(QString("%1 %2").arg(truth.structure_m[beam]).arg(r)));
        ++direct;
      } else if (phi > 0.3) {  // beyond the surface: no truth, a ghost in the image
        QVERIFY(std::isnan(truth.structure_m[beam]));
        const int g = binOf(r) + 1;
        ghost_echo += ping.at(g, beam);
        ghost_floor += ping.at(g - 40, beam);
        ++ghosts;
      }
    }
    QVERIFY(direct > 100 && ghosts > 20);
    QVERIFY(st.ghost_hits > 0);
    QVERIFY2(ghost_echo > 2 * ghost_floor,
             qPrintable(QString("%1 %2").arg(ghost_echo).arg(ghost_floor)));
    // The pulse: bins up to pulse_length behind the leading edge are bright, beyond are not.
    const int beam = 128, lead = binOf(4.0 / std::cos(m.beamAngleDeg(beam) * M_PI / 180));
    double inside = 0, behind = 0;
    for (int bb = 118; bb < 138; ++bb) {
      inside += ping.at(lead + 2, bb);
      behind += ping.at(lead + 8, bb);
    }
    QVERIFY2(inside > 4 * behind, qPrintable(QString("%1 %2").arg(inside).arg(behind)));
    // Without the surface bounce no ghost; without side lobes a narrow pillar stays narrow.
    SonarModel quiet = m;
    quiet.surface_reflection = 0;
    SonarPingStats st0;
    simulateSonarPing(quiet, tg, 9, 0, &st0);
    QCOMPARE(st0.ghost_hits, std::size_t{0});
    MeshBuilder pillar;
    pillar.addBox(at(4.25, 0, -1), {0.5, 20, 0.04}, 0.5f);  // about 4 beams wide at phi = 0
    RayCaster prc(pillar.mesh());
    tg.structure = &prc;
    const auto besideLevel = [&](const SonarModel& model) {
      const SonarPing p = simulateSonarPing(model, tg, 9, 1);
      const int lb = binOf(4.0) + 1;
      double sum = 0;
      for (int bb = 128 + 6; bb < 128 + 14; ++bb) sum += p.at(lb, bb) + p.at(lb, 255 - bb);
      return sum / 16;
    };
    SonarModel no_lobes = m;
    no_lobes.sidelobe_db = -100;
    const double with_lobes = besideLevel(m), without = besideLevel(no_lobes);
    QVERIFY2(with_lobes > 1.3 * without, qPrintable(QString("%1 %2").arg(with_lobes).arg(without)));
  }
};

QTEST_APPLESS_MAIN(TestSimGeometry)
#include "test_sim_geometry.moc"
