// Whole simulated missions: they validate with wl::readMission, are byte-for-byte
// deterministic per seed, their scans put back with the truth poses lie on the truth
// mesh, tilted-away scans come back nearly empty, and the sonar pings hold the
// structure above the noise floor, and truth/observed.ply holds exact hits on the
// structure in its own frame; naming no sea state is naming the rough one. Short
// missions with fewer azimuth steps keep each case to a few seconds.
#include <tbb/global_control.h>

#include <QtTest/QtTest>
#include <algorithm>
#include <array>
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

bool sameBytes(const fs::path& p, const fs::path& q) {
  const auto size = fs::file_size(p);
  if (fs::file_size(q) != size) return false;
  std::string x(size, '\0'), y(size, '\0');
  std::ifstream(p, std::ios::binary).read(x.data(), static_cast<std::streamsize>(size));
  std::ifstream(q, std::ios::binary).read(y.data(), static_cast<std::streamsize>(size));
  return x == y;
}

// Files of mission a that mission b holds with the same bytes; *different names the
// first one b lacks or holds with other bytes (empty when none).
std::size_t identicalFiles(const fs::path& a, const fs::path& b, std::string* different) {
  std::size_t same = 0;
  different->clear();
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), a);
    if (fs::exists(b / rel) && sameBytes(e.path(), b / rel))
      ++same;
    else if (different->empty())
      *different = rel.string();
  }
  return same;
}

std::size_t fileCount(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) n += e.is_regular_file();
  return n;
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
    std::string different;
    const std::size_t files = identicalFiles(a, b, &different);
    QVERIFY2(different.empty(), different.c_str());
    QVERIFY(files > 20 + 30 + 5);
    QVERIFY(slurp(a / "truth/trajectory.tum") != slurp(c / "truth/trajectory.tum"));
    QVERIFY(slurp(a / "lidar/000010.pcd") != slurp(c / "lidar/000010.pcd"));
  }

  // No --sea is --sea rough, every file byte for byte; truth.json names the state, the
  // mission name stays the plain scene-seed one. Another sea state changes the ride.
  void roughIsTheDefaultSeaState() {
    const fs::path a = test::scratchDir("sim_sea_default"), b = test::scratchDir("sim_sea_rough"),
                   c = test::scratchDir("sim_sea_moderate");
    SimOptions o = quick("platform", a, 3);
    o.azimuth_steps = 64;  // every file still written, the ray casting is not under test
    simulateMission(o, Progress::null());
    o.sea = "rough";
    o.out = b;
    simulateMission(o, Progress::null());
    std::string different;
    const std::size_t files = identicalFiles(a, b, &different);
    QVERIFY2(different.empty(), different.c_str());
    QCOMPARE(files, fileCount(b));
    QVERIFY(files > 20 + 30 + 5);
    std::ifstream truth_file(a / "truth/truth.json");
    const auto tj = nlohmann::json::parse(truth_file);
    QCOMPARE(tj.at("sea").at("sea_state").at("name").get<std::string>(), std::string("rough"));
    QCOMPARE(readMission(a).name, std::string("platform-seed3"));
    o.sea = "moderate";
    o.sonar = false;
    o.out = c;
    simulateMission(o, Progress::null());
    QVERIFY(!sameBytes(a / "truth/vehicle_in_world.tum", c / "truth/vehicle_in_world.tum"));
    QCOMPARE(readMission(c).name, std::string("platform-seed3-moderate"));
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

  // truth/observed.ply: every point is an exact hit, so it lies on structure.ply (the
  // float hit point o + t d is ~1e-5 m off at 50 m; 1 mm asserted) in the structure
  // frame, also for the floating platform, whose structure moves in the world. None lies
  // on the jetty deck's top face: the LiDAR 1.1 m above the water looks at most 24.8
  // degrees up and the deck top is at 2.0 m, so no ray meets it from above. The file is
  // the same bytes with one worker thread as with all of them.
  void observedSurfaceOnTheStructure() {
    for (const char* scene : {"jetty", "platform"}) {
      const fs::path dir = test::scratchDir(std::string("sim_observed_") + scene);
      SimOptions o = quick(scene, dir, 4);
      o.duration_s = 3;
      const SimSummary sum = simulateMission(o, Progress::null());
      const PointCloud obs = readPlyCloud(dir / "truth/observed.ply");
      const TriangleMesh mesh = readPlyMesh(dir / "truth/structure.ply");
      QVERIFY(obs.hasSource());
      QCOMPARE(obs.size(), sum.observed_points);
      const auto lidar = std::count(obs.source.begin(), obs.source.end(), std::uint8_t(0));
      QVERIFY2(lidar > 2000, qPrintable(QString("%1: %2 LiDAR points").arg(scene).arg(lidar)));
      double worst = 0;
      for (std::size_t i = 0; i < obs.size(); i += 3)
        worst = std::max(worst, distanceToMesh(obs.points[i].cast<double>(), mesh));
      QVERIFY2(worst < 1e-3, qPrintable(QString("%1: worst %2 m").arg(scene).arg(worst)));
      // Thinned to one point per 5 cm cube.
      std::vector<std::array<long, 3>> cells;
      for (const auto& p : obs.points)
        cells.push_back({std::lround(std::floor(p.x() / 0.05)),
                         std::lround(std::floor(p.y() / 0.05)),
                         std::lround(std::floor(p.z() / 0.05))});
      std::sort(cells.begin(), cells.end());
      QVERIFY(std::adjacent_find(cells.begin(), cells.end()) == cells.end());
      if (std::string(scene) != "jetty") continue;
      const auto tj = nlohmann::json::parse(slurp(dir / "truth/truth.json"));
      const float deck_top = tj.at("structure").at("parameters").at("deck_top_m").get<float>();
      TriangleMesh deck_top_faces, other_faces;
      deck_top_faces.vertices = other_faces.vertices = mesh.vertices;
      for (const auto& f : mesh.faces) {
        const Eigen::Vector3f a = mesh.vertices[f[0]], b = mesh.vertices[f[1]],
                              c = mesh.vertices[f[2]];
        const bool flat = std::abs(a.z() - deck_top) < 1e-4f &&
                          std::abs(b.z() - deck_top) < 1e-4f && std::abs(c.z() - deck_top) < 1e-4f;
        (flat && (b - a).cross(c - a).z() > 0 ? deck_top_faces : other_faces).faces.push_back(f);
      }
      QVERIFY(!deck_top_faces.faces.empty());  // the deck slab's top (upward normal)
      // A point lies on the deck top when it is on it and not also on another face: hits
      // on the deck's side faces just below the top edge and on railing posts just above
      // the deck are within 1 mm of the top face too (seen: ~70 in this run).
      // Sonar points are all below the water (the surface is not a sonar target): the
      // tide keeps the level within 0.6 m of the mean.
      const auto onDeckTop = [&](const Eigen::Vector3d& q) {
        return std::abs(q.z() - deck_top) < 0.01 && distanceToMesh(q, deck_top_faces) < 1e-3 &&
               distanceToMesh(q, other_faces) > 1e-3;
      };
      QVERIFY(onDeckTop({1.0, 1.0, deck_top}) && !onDeckTop({1.0, 4.0, deck_top - 5e-4}));
      std::size_t on_deck = 0, sonar = 0;
      for (std::size_t i = 0; i < obs.size(); ++i) {
        if (onDeckTop(obs.points[i].cast<double>())) ++on_deck;
        if (obs.source[i] == 1) {
          ++sonar;
          QVERIFY(obs.points[i].z() < 0.7f);
        }
      }
      QCOMPARE(on_deck, std::size_t(0));
      QVERIFY2(sonar > 0, "the 3 s jetty run passes a pillar within sonar range");
      // Independent of the thread count.
      const fs::path single = test::scratchDir("sim_observed_jetty_1thread");
      {
        tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
        o.out = single;
        simulateMission(o, Progress::null());
      }
      QVERIFY(slurp(single / "truth/observed.ply") == slurp(dir / "truth/observed.ply"));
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
    QVERIFY2(upright > 10 * SimSummary::emptyThreshold(rays), qPrintable(QString::number(upright)));
    QVERIFY2(tilted < SimSummary::emptyThreshold(rays), qPrintable(QString::number(tilted)));
  }

  void sonarSeesTheSubmergedStructure() {
    const fs::path dir = test::scratchDir("sim_sonar");
    SimOptions o = quick("jetty", dir, 2);
    o.duration_s = 7;      // the first pillar passes come after ~5 s (the vehicle crabs
    o.azimuth_steps = 64;  // against the current, so its fan sweeps obliquely)
    simulateMission(o, Progress::null());
    const Mission m = readMission(dir);
    const SonarPing bg = readSonarPgm(dir / m.sonar->background);
    auto bright = [](const SonarPing& p) {
      return std::count_if(p.intensity.begin(), p.intensity.end(),
                           [](std::uint8_t v) { return v > 150; });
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
