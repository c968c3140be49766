// Combined mode (seed paper Algorithm 3; docs/sonar.md) on a short simulated jetty with
// sonar, placed through the truth trajectory so the test is about the sonar half:
// - combined differs from offline exactly where it should: registration and refinement
//   are shared, the sonar stage runs, dense.ply gains source-1 points, the occupancy
//   grid is the union, and report.json carries stages.sonar;
// - each sonar parameter changes what it should and nothing else (extrinsics move the
//   points by the change, sound speed scales ranges, the clock offset and the pose rule
//   move points, the surface depth changes the rejections, the sonar's log-odds and pose
//   interval change the grid but not the points, the detector and its clusters change
//   the detections);
// - the source of every element reaches the outputs (the seed paper's Fig. 18):
//   occupancy.ply's and mesh.ply's vertex property `source` holds both sensors in combined
//   mode, the sonar's below the water and the LiDAR's above, with both meshers; offline,
//   every element is the LiDAR's.
#include <QtTest/QtTest>
#include <fstream>
#include <map>
#include <stdexcept>

#include "core/common/error.hpp"
#include "core/io/ply.hpp"
#include "core/io/scan_sequence.hpp"
#include "core/io/tum.hpp"
#include "core/occupancy/occupancy_export.hpp"
#include "core/pipeline/pipeline.hpp"
#include "core/pipeline/sonar_stage.hpp"
#include "core/sim/simulator.hpp"
#include "core/sonar/detector_factory.hpp"
#include "core/sonar/mission_ping.hpp"
#include "tests/common/sim_mission.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;
namespace fs = std::filesystem;

namespace {

fs::path g_mission;

bool hasStage(const ReconstructResult& r, const std::string& name) {
  for (const auto& s : r.stages)
    if (s.name == name) return true;
  return false;
}

// The stage's record; a missing stage is a test failure, not a null pointer.
const StageRecord& stage(const ReconstructResult& r, const std::string& name) {
  for (const auto& s : r.stages)
    if (s.name == name) return s;
  throw std::runtime_error("no stage " + name + " in the run");
}

// fresh: an empty output folder; else the folder is kept (its stage cache re-used, so only
// the stages a changed parameter invalidates run).
ReconstructResult run(ReconstructMode mode, const std::string& scratch,
                      const std::string& mesher = {}, bool fresh = true) {
  ReconstructOptions o;
  o.input = g_mission;
  if (fresh) {
    o.out_dir = test::scratchDir(scratch);
  } else {
    const char* env = std::getenv("WATERLINE_TEST_TMP");
    o.out_dir = (env ? fs::path(env) : fs::temp_directory_path() / "waterline-tests") / scratch;
    fs::create_directories(o.out_dir);
  }
  o.mode = mode;
  o.params.set("trajectory_file", (g_mission / "truth/trajectory.tum").string());
  o.params.set("dt_s", 0.1);  // every scan a map scan: ping poses 0.1 s apart
  if (!mesher.empty()) o.params.set("mesher", mesher);
  return reconstruct(o, Progress::null());
}

// The water level in the map frame: the truth trajectory's frame is the structure's (z up),
// split at the mission's mean water level (truth.json structure.waterline_split_m).
double waterLevel() {
  std::ifstream in(g_mission / "truth/truth.json");
  return nlohmann::json::parse(in).at("structure").at("waterline_split_m").get<double>();
}

// Per source (0, 1, 2): how many points, and how many of them lie below z.
struct SourceSplit {
  std::size_t count[3] = {0, 0, 0}, below[3] = {0, 0, 0};
  double belowShare(int s) const { return count[s] ? double(below[s]) / double(count[s]) : 0.0; }
  QString text() const {
    return QString("lidar %1 (%2 below), sonar %3 (%4 below), both %5 (%6 below)")
        .arg(count[0])
        .arg(below[0])
        .arg(count[1])
        .arg(below[1])
        .arg(count[2])
        .arg(below[2]);
  }
};

SourceSplit splitBySource(const std::vector<Eigen::Vector3f>& points,
                          const std::vector<std::uint8_t>& source, double z) {
  SourceSplit s;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int k = std::min<int>(source[i], 2);
    ++s.count[k];
    s.below[k] += points[i].z() < z;
  }
  return s;
}

// The sonar half on its own, as the sonar stage runs it, for one parameter set.
sonar::SonarMappingResult mapWith(const ParameterSet& given) {
  const ScanSequence seq = ScanSequence::open(g_mission);
  const ParameterSet p = effectiveParameters(given, seq);
  // The truth trajectory at every scan, as the pipeline test's registration gives it.
  const Mission& m = *seq.mission();
  auto detector = sonar::makeDetector(p.getString("sonar_detector"), detectorParamsFrom(p));
  detector->calibrate(sonar::readMissionBackground(m));
  sonar::PingSource src;
  src.count = m.sonar->pings.size();
  src.time = [&](std::size_t i) { return m.sonar->pings[i].t; };
  src.load = [&](std::size_t i) { return sonar::readMissionPing(m, i); };
  const Trajectory truth = readTum(g_mission / "truth/trajectory.tum");
  return sonar::mapSonar(src, *detector, truth, sonarMappingParamsFrom(p, &m));
}

// Mean probability of the occupied leaves (many reach the clamp either way).
double meanOccupied(const octomap::OcTree& t) {
  double sum = 0;
  std::size_t n = 0;
  for (auto it = t.begin_leafs(); it != t.end_leafs(); ++it)
    if (it->getOccupancy() > 0.5) {
      sum += it->getOccupancy();
      ++n;
    }
  return n ? sum / n : 0;
}

}  // namespace

class TestCombined : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { g_mission = test::sonarJettyMission("combined_mission"); }

  void combinedDiffersFromOffline() {
    const ReconstructResult off = run(ReconstructMode::Offline, "combined_off");
    const ReconstructResult comb = run(ReconstructMode::Combined, "combined_on");
    QVERIFY(!hasStage(off, "sonar"));
    QVERIFY(hasStage(comb, "sonar"));
    for (const char* same : {"registration", "refinement"})
      QCOMPARE(stage(comb, same).hash, stage(off, same).hash);
    for (const char* differs : {"dense", "occupancy", "occupancy_export", "mesh"})
      QVERIFY2(stage(comb, differs).hash != stage(off, differs).hash, differs);
    const nlohmann::json& s = comb.report.at("stages").at("sonar");
    const std::uint64_t accepted = s.at("accepted");
    QVERIFY2(accepted > 1000, qPrintable(QString::fromStdString(s.dump())));
    QVERIFY(s.at("pings_used").get<std::uint64_t>() > 100);
    // dense.ply: the offline cloud plus exactly the accepted detections, source 1.
    const PointCloud d_off = readPlyCloud(off.report_file.parent_path() / "dense.ply");
    const PointCloud d_comb = readPlyCloud(comb.report_file.parent_path() / "dense.ply");
    QCOMPARE(d_comb.size(), d_off.size() + accepted);
    std::size_t sonar_points = 0;
    for (std::uint8_t src : d_comb.source) sonar_points += src == 1;
    QCOMPARE(sonar_points, std::size_t(accepted));
    for (std::uint8_t src : d_off.source) QCOMPARE(int(src), 0);
    // The sonar points are under water (the structure's submerged part and the bed).
    QVERIFY(stage(comb, "occupancy").summary.contains("sonar_union"));
    QVERIFY(fs::exists(comb.report_file.parent_path() / "sonar.ply"));
    QVERIFY(!fs::exists(off.report_file.parent_path() / "sonar.ply"));
  }

  // occupancy.ply and mesh.ply carry the source of every voxel and vertex. Measured on
  // this mission (12 s calm jetty, truth trajectory): sonar voxels 100 % below the water,
  // LiDAR voxels 1.1 % below; mesh vertices sonar 99.8 % (Poisson) / 100 % (BPA) below,
  // LiDAR 0.4 % / 0.5 % below (the shares are printed).
  // The bounds leave room for the band where the sensors meet: sonar echoes from the
  // piles just under the surface fill voxels that straddle it, and LiDAR returns off the
  // water surface sit at the level itself.
  void sourcesReachOccupancyAndMesh() {
    const double z = waterLevel();
    const ReconstructResult off = run(ReconstructMode::Offline, "combined_off", {}, false);
    const ReconstructResult comb = run(ReconstructMode::Combined, "combined_on", {}, false);
    const fs::path off_dir = off.report_file.parent_path(), dir = comb.report_file.parent_path();
    // Offline: the property exists (one format) and every voxel and vertex is the LiDAR's.
    const OccupiedVoxels occ_off = readOccupancyPly(off_dir / "occupancy.ply");
    QCOMPARE(occ_off.centres.source.size(), occ_off.centres.size());
    for (std::uint8_t v : occ_off.centres.source) QCOMPARE(int(v), 0);
    const TriangleMesh mesh_off = readPlyMesh(off_dir / "mesh.ply");
    QCOMPARE(mesh_off.vertex_source.size(), mesh_off.vertices.size());
    for (std::uint8_t v : mesh_off.vertex_source) QCOMPARE(int(v), 0);
    // Combined: both sensors in the grid, the sonar's below the water, the LiDAR's above.
    const OccupiedVoxels occ = readOccupancyPly(dir / "occupancy.ply");
    QCOMPARE(occ.centres.source.size(), occ.centres.size());
    const SourceSplit v = splitBySource(occ.centres.points, occ.centres.source, z);
    qInfo() << "water level" << z << "m; voxels:" << v.text();
    QVERIFY2(v.count[0] > 100 && v.count[1] > 100, qPrintable(v.text()));
    QVERIFY2(v.belowShare(1) > 0.9, qPrintable(v.text()));
    QVERIFY2(v.belowShare(0) < 0.1, qPrintable(v.text()));
    const nlohmann::json& ex = stage(comb, "occupancy_export").summary;
    QCOMPARE(ex.at("source_sonar_voxels").get<std::size_t>(), v.count[1]);
    // Both meshers: the vertices take their nearest dense point's source.
    for (const char* mesher : {"poisson", "bpa"}) {
      const ReconstructResult r = run(ReconstructMode::Combined, "combined_on", mesher, false);
      QCOMPARE(stage(r, "mesh").summary.at("mesher").get<std::string>(), std::string(mesher));
      const TriangleMesh mesh = readPlyMesh(dir / "mesh.ply");
      QCOMPARE(mesh.vertex_source.size(), mesh.vertices.size());
      const SourceSplit m = splitBySource(mesh.vertices, mesh.vertex_source, z);
      const QString what = QString(mesher) + ": " + m.text();
      qInfo() << "mesh vertices," << what << "in" << stage(r, "mesh").wall_s << "s, sources in"
              << stage(r, "mesh").summary.at("vertex_source_s").get<double>() << "s";
      QVERIFY2(m.count[0] > 100 && m.count[1] > 100 && m.count[2] == 0, qPrintable(what));
      QVERIFY2(m.belowShare(1) > 0.9, qPrintable(what));
      QVERIFY2(m.belowShare(0) < 0.1, qPrintable(what));
      QCOMPARE(stage(r, "mesh").summary.at("sonar_vertices").get<std::size_t>(), m.count[1]);
    }
  }

  void noSonarIsRefusedBeforeAnyStageRuns() {
    const fs::path no_sonar =
        test::simulatedMission("boat", 2, sim::SimOptions{}.seed, "combined_nosonar", 500);
    ReconstructOptions r;
    r.input = no_sonar;
    r.out_dir = test::scratchDir("combined_nosonar_out");
    r.mode = ReconstructMode::Combined;
    try {
      reconstruct(r, Progress::null());
      QFAIL("combined mode accepted a mission without sonar");
    } catch (const InputError& e) {
      QCOMPARE(e.file(), no_sonar / "mission.json");
    }
    QVERIFY(!fs::exists(r.out_dir / ".cache") || fs::is_empty(r.out_dir / ".cache"));
  }

  void sonarParametersChangeWhatTheyShould() {
    const ParameterSet base;
    const sonar::SonarMappingResult r0 = mapWith(base);
    QVERIFY(r0.points.size() > 1000);
    // Extrinsic translation: every point moves by exactly the change's length.
    ParameterSet moved = base;
    const ScanSequence seq = ScanSequence::open(g_mission);
    const Eigen::Vector3d b =
        effectiveParameters(base, seq).getVec3("sonar_to_lidar_translation_m");
    moved.set("sonar_to_lidar_translation_m", nlohmann::json::array({b.x() + 0.1, b.y(), b.z()}));
    const sonar::SonarMappingResult r1 = mapWith(moved);
    QCOMPARE(r1.points.size(), r0.points.size());
    for (std::size_t i = 0; i < r0.points.size(); i += 97)
      QVERIFY(std::abs((r1.points[i] - r0.points[i]).norm() - 0.1) < 1e-3);
    // Sound speed: ranges scale by true / assumed.
    ParameterSet slow = base;
    slow.set("sonar_sound_speed_mps", 1450.0);
    const sonar::SonarMappingResult r2 = mapWith(slow);
    // (The surface rejections see the shorter ranges too, so a few detections change
    // side: compare those of beams with one accepted detection in both runs.)
    const auto oneEach = [](const sonar::SonarDetections& d) {
      std::map<std::pair<std::uint32_t, float>, std::vector<float>> m;
      for (std::size_t i = 0; i < d.ping.size(); ++i)
        m[{d.ping[i], d.bearing_rad[i]}].push_back(d.range_m[i]);
      return m;
    };
    const auto m0 = oneEach(r0.detections), m2 = oneEach(r2.detections);
    std::size_t compared = 0;
    for (const auto& [key, ranges] : m0) {
      const auto it = m2.find(key);
      if (ranges.size() != 1 || it == m2.end() || it->second.size() != 1) continue;
      QVERIFY(std::abs(it->second[0] - ranges[0] * 1450 / 1500) < 1e-4);
      ++compared;
    }
    QVERIFY(compared > 0.9 * r0.detections.range_m.size() / 2);
    // Clock offset and pose rule: the same detections placed elsewhere.
    for (auto [key, value] : {std::pair<const char*, nlohmann::json>{"sonar_clock_offset_s", 0.2},
                              {"sonar_pose", "last_scan"}}) {
      ParameterSet p = base;
      p.set(key, value);
      const sonar::SonarMappingResult r = mapWith(p);
      double moved_m = 0;
      const std::size_t n = std::min(r.points.size(), r0.points.size());
      for (std::size_t i = 0; i < n; ++i) moved_m += (r.points[i] - r0.points[i]).norm();
      QVERIFY2(moved_m / n > 0.005, key);
    }
    // Surface depth 0: every upward beam is at or beyond the surface: more rejections.
    ParameterSet shallow = base;
    shallow.set("sonar_depth_m", 0.0);
    const sonar::SonarMappingResult r3 = mapWith(shallow);
    QVERIFY(r3.stats.rejected_above_water + r3.stats.rejected_ghost >
            r0.stats.rejected_above_water + r0.stats.rejected_ghost);
    QVERIFY(r3.points.size() < r0.points.size());
    // The sonar's log-odds and pose interval: the grid changes, the points do not.
    ParameterSet sure = base;
    sure.set("sonar_prob_hit", 0.9);
    const sonar::SonarMappingResult r4 = mapWith(sure);
    QCOMPARE(r4.points.size(), r0.points.size());
    QVERIFY(meanOccupied(*r4.tree) > meanOccupied(*r0.tree) + 0.01);
    ParameterSet every = base;
    every.set("sonar_interval_m", 0.0);
    every.set("sonar_interval_deg", 0.0);
    const sonar::SonarMappingResult r5 = mapWith(every);
    QCOMPARE(r5.points.size(), r0.points.size());
    QVERIFY(r5.occupancy.occupied_updates > r0.occupancy.occupied_updates);
    // The detector and the paper filter's clusters: other detections.
    ParameterSet paper = base;
    paper.set("sonar_detector", "regions");
    const sonar::SonarMappingResult r6 = mapWith(paper);
    QVERIFY(r6.detections.range_m != r0.detections.range_m);
    paper.set("sonar_clusters", 2);
    const sonar::SonarMappingResult r7 = mapWith(paper);
    QVERIFY(r7.detections.range_m != r6.detections.range_m);
  }
};

QTEST_GUILESS_MAIN(TestCombined)
#include "test_combined.moc"
