// Whole simulated missions: they validate with wl::readMission, are byte-for-byte
// deterministic per seed, their scans put back with the truth poses lie on the truth
// mesh, tilted-away scans come back nearly empty, and the sonar pings hold the
// structure above the noise floor. Short missions with fewer azimuth steps keep each
// case to a few seconds.
#include <QtTest/QtTest>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "core/io/mission.hpp"
#include "core/io/pcd.hpp"
#include "core/io/ply.hpp"
#include "core/io/sonar_ping.hpp"
#include "core/io/tum.hpp"
#include "core/sim/lidar_model.hpp"
#include "core/sim/ray_caster.hpp"
#include "core/sim/scene.hpp"
#include "core/sim/simulator.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;
using namespace wl::sim;
namespace fs = std::filesystem;

namespace {

SimOptions quick(const std::string& scene, const fs::path& out, std::uint64_t seed = 1) {
  SimOptions o;
  o.scene = scene;
  o.duration_s = 2.0;
  o.seed = seed;
  o.azimuth_steps = 500;
  o.out = out;
  return o;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double distanceToMesh(const Eigen::Vector3d& p, const TriangleMesh& m) {
  double best = 1e300;
  for (const auto& f : m.faces) {
    const Eigen::Vector3d a = m.vertices[f[0]].cast<double>(), b = m.vertices[f[1]].cast<double>(),
                          c = m.vertices[f[2]].cast<double>();
    // Cheap reject by bounding sphere before the exact test.
    const Eigen::Vector3d centre = (a + b + c) / 3.0;
    const double r = std::max({(a - centre).norm(), (b - centre).norm(), (c - centre).norm()});
    if ((p - centre).norm() - r > best) continue;
    best = std::min(best, (closestOnTriangle(p, a, b, c) - p).norm());
  }
  return best;
}

}  // namespace

class TestSimMission : public QObject {
  Q_OBJECT
 private slots:
  void missionValidates() {
    const fs::path dir = test::scratchDir("sim_valid");
    const SimSummary s = simulateMission(quick("jetty", dir), Progress::null());
    const Mission m = readMission(dir);
    QCOMPARE(m.scans.size(), std::size_t(20));  // 2 s at 10 Hz
    QCOMPARE(s.scans, std::size_t(20));
    QVERIFY(m.hasTruth());
    QVERIFY(m.sonar.has_value());
    QCOMPARE(m.sonar->pings.size(), s.pings);
    QVERIFY(s.pings >= 29 && s.pings <= 31);  // 15 Hz with a phase offset
    QVERIFY(fs::exists(dir / m.sonar->background));
    const Pose truth = Rig::standard().sonarToLidar();
    QVERIFY((m.sonar_to_lidar.matrix() - truth.matrix()).norm() < 1e-9);
    const auto tj = nlohmann::json::parse(slurp(dir / "truth/truth.json"));
    const Pose tj_ext = extrinsicsFromJson(tj.at("sonar_to_lidar"), dir / "truth/truth.json");
    QVERIFY((tj_ext.matrix() - truth.matrix()).norm() < 1e-9);
    QVERIFY(tj.at("characteristic_lengths").at("L_m").get<double>() > 40);
    QCOMPARE(readTum(dir / "truth/trajectory.tum").size(), m.scans.size());
    const TriangleMesh mesh = readPlyMesh(dir / "truth/structure.ply");
    QCOMPARE(mesh.face_submerged.size(), mesh.faces.size());
    QVERIFY(std::count(mesh.face_submerged.begin(), mesh.face_submerged.end(), 1) > 100);
    // Scans are readable binary PCD with intensity.
    const PointCloud c = readPcd(dir / m.scans[3].file);
    QVERIFY(c.size() > 100 && c.hasIntensity());
    // Sonar off: a LiDAR-only mission.
    SimOptions o = quick("boat", test::scratchDir("sim_nosonar"));
    o.sonar = false;
    simulateMission(o, Progress::null());
    QVERIFY(!readMission(o.out).sonar.has_value());
  }

  void deterministicPerSeed() {
    const fs::path a = test::scratchDir("sim_det_a"), b = test::scratchDir("sim_det_b"),
                   c = test::scratchDir("sim_det_c");
    simulateMission(quick("platform", a, 5), Progress::null());
    simulateMission(quick("platform", b, 5), Progress::null());
    simulateMission(quick("platform", c, 6), Progress::null());
    std::size_t files = 0;
    for (const auto& e : fs::recursive_directory_iterator(a)) {
      if (!e.is_regular_file()) continue;
      const fs::path rel = fs::relative(e.path(), a);
      QVERIFY2(fs::exists(b / rel), qPrintable(QString::fromStdString(rel.string())));
      QVERIFY2(slurp(e.path()) == slurp(b / rel), qPrintable(QString::fromStdString(rel.string())));
      ++files;
    }
    QVERIFY(files > 20 + 30 + 5);
    QVERIFY(slurp(a / "truth/trajectory.tum") != slurp(c / "truth/trajectory.tum"));
    QVERIFY(slurp(a / "lidar/000010.pcd") != slurp(c / "lidar/000010.pcd"));
  }

  void pointsLieOnTheTruthMesh() {
    // Every scan put back with its truth pose (structure frame) lies on the truth mesh
    // within the range noise: 2 cm sigma, so 99 % within 8 cm (the rest are the
    // sparse spurious water returns) and the median within 2 cm.
    for (const char* scene : {"jetty", "boat"}) {
      const fs::path dir = test::scratchDir(std::string("sim_onmesh_") + scene);
      simulateMission(quick(scene, dir, 3), Progress::null());
      const Mission m = readMission(dir);
      const Trajectory truth = readTum(dir / "truth/trajectory.tum");
      const TriangleMesh mesh = readPlyMesh(dir / "truth/structure.ply");
      std::vector<double> d;
      for (std::size_t k = 0; k < m.scans.size(); k += 6) {
        const PointCloud c = readPcd(dir / m.scans[k].file);
        const std::size_t step = std::max<std::size_t>(1, c.size() / 150);
        for (std::size_t i = 0; i < c.size(); i += step)
          d.push_back(distanceToMesh(truth[k].pose * c.points[i].cast<double>(), mesh));
      }
      QVERIFY(d.size() > 200);
      std::sort(d.begin(), d.end());
      const double median = d[d.size() / 2], p99 = d[d.size() * 99 / 100];
      QVERIFY2(median < 0.02 && p99 < 0.08,
               qPrintable(QString("%1: median %2 p99 %3").arg(scene).arg(median).arg(p99)));
    }
  }

  void tiltedAwayScanIsNearlyEmpty() {
    // The vehicle 12 m north of the jetty heading east (jetty to starboard). Upright the
    // LiDAR sees the jetty; a wake rolling it 18 degrees port-down lifts the field of
    // view on the jetty side above the railing: the scan is nearly empty (the other
    // side of the sweep looks down at open water, which returns nothing).
    Rng rng(1);
    const Scene scene = makeScene("jetty", rng, 0.0);
    RayCaster rc(scene.mesh);
    LidarSpec spec;
    spec.azimuth_steps = 1000;
    WaterPlane water;
    const Pose mount = Rig::standard().T_vehicle_lidar;
    auto count = [&](double roll_deg) {
      const Pose T = poseFromXyzRpyDeg({0, 12, 0}, {roll_deg, 0, 0}) * mount;
      LidarScanStats st;
      simulateLidarScan(rc, scene.reflectivity, spec, T, water, 1, 0, &st);
      return st.returns;
    };
    const std::size_t upright = count(0), tilted = count(-18);
    const std::size_t rays = 64 * 1000;
    QVERIFY2(upright > 10 * SimSummary::emptyThreshold(rays),
             qPrintable(QString::number(upright)));
    QVERIFY2(tilted < SimSummary::emptyThreshold(rays), qPrintable(QString::number(tilted)));
  }

  void sonarSeesTheSubmergedStructure() {
    const fs::path dir = test::scratchDir("sim_sonar");
    SimOptions o = quick("jetty", dir, 2);
    o.duration_s = 7;       // the first pillar passes come after ~5 s (the vehicle crabs
    o.azimuth_steps = 64;   // against the current, so its fan sweeps obliquely)
    simulateMission(o, Progress::null());
    const Mission m = readMission(dir);
    const SonarPing bg = readSonarPgm(dir / m.sonar->background);
    auto bright = [](const SonarPing& p) {
      return std::count_if(p.intensity.begin(), p.intensity.end(), [](std::uint8_t v) { return v > 150; });
    };
    // Background: noise only; Rayleigh tails above 150 are very rare (< 0.05 %).
    QVERIFY(bright(bg) < static_cast<long>(bg.intensity.size() / 2000));
    // Passing a pillar row 3-4 m to starboard, its echo stands out: many more
    // pixels above 150 than the background's noise tail gives.
    long best = 0;
    for (const auto& p : m.sonar->pings) best = std::max(best, bright(readSonarPgm(dir / p.file)));
    QVERIFY2(best > 30 && best > 20 * std::max(1L, static_cast<long>(bright(bg))),
             qPrintable(QString("%1 vs background %2").arg(best).arg(bright(bg))));
    const auto tj = nlohmann::json::parse(slurp(dir / "truth/truth.json"));
    QVERIFY(tj.at("sonar").at("structure_ray_hits").get<long>() > 100);
  }
};

QTEST_APPLESS_MAIN(TestSimMission)
#include "test_sim_mission.moc"
