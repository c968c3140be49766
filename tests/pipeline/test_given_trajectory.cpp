// The registration stage with a given trajectory (parameter trajectory_file,
// `waterline-cli reconstruct --trajectory FILE.tum`) on a short simulated jetty mission:
// - with the simulator's truth/trajectory.tum, evaluate's ATE is ~0 (the poses are the
//   truth's, only re-printed with 9 significant digits) and the mesh meets accuracy and
//   completeness figures set by the voxel size (below);
// - a file covering half the mission: the other scans are rejected as no_pose and
//   counted in report.json;
// - missing file, malformed line (InputError with its line number), no matching time
//   stamp: clear InputErrors; through the CLI, exit code 3;
// - the registration stage's cache key follows the file's content.
#include <QtTest/QtTest>
#include <fstream>
#include <sstream>

#include "core/common/error.hpp"
#include "core/eval/evaluation.hpp"
#include "core/io/tum.hpp"
#include "core/pipeline/pipeline.hpp"
#include "core/sim/simulator.hpp"
#include "tests/common/cli_runner.hpp"
#include "tests/common/sim_mission.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;
namespace fs = std::filesystem;

namespace {

fs::path g_mission;

ReconstructOptions options(const fs::path& out, const fs::path& trajectory) {
  ReconstructOptions o;
  o.input = g_mission;
  o.out_dir = out;
  o.mode = ReconstructMode::Offline;
  o.params.set("trajectory_file", trajectory.string());
  return o;
}

const StageRecord& stage(const ReconstructResult& r, const std::string& name) {
  for (const auto& s : r.stages)
    if (s.name == name) return s;
  throw std::runtime_error("stage " + name + " did not run");
}

std::vector<std::string> lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

void writeLines(const fs::path& file, const std::vector<std::string>& ls) {
  std::ofstream out(file);
  for (const auto& l : ls) out << l << "\n";
}

// The InputError of running the pipeline with this trajectory file (empty: none thrown).
std::optional<InputError> inputErrorOf(const fs::path& trajectory) {
  try {
    reconstruct(options(test::scratchDir("given_traj_err"), trajectory), Progress::null());
  } catch (const InputError& e) {
    return e;
  }
  return std::nullopt;
}

int runCli(const QStringList& args) { return test::runCli(args, 300000).code; }

}  // namespace

class TestGivenTrajectory : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    g_mission = test::simulatedMission("jetty", 20, 3, "given_traj_mission", 1000);
  }

  void truthTrajectoryGivesZeroAteAndAGoodMesh() {
    const fs::path out = test::scratchDir("given_traj_truth");
    const fs::path truth = g_mission / "truth/trajectory.tum";
    const ReconstructResult r = reconstruct(options(out, truth), Progress::null());
    const auto& rep = r.report;
    // 20 s at dt = 1 s: one scan per second, none rejected (the sim's jetty scans are
    // never sky-looking this early), no ICP.
    QCOMPARE(rep["scans"]["used"].get<int>(), 20);
    QCOMPARE(rep["scans"]["rejected_by_reason"]["no_pose"].get<int>(), 0);
    QCOMPARE(rep["icp"]["registrations"].get<int>(), 0);
    QCOMPARE(rep["stages"]["registration"]["trajectory_source"].get<std::string>(), truth.string());
    for (const char* f : {"trajectory.tum", "map.ply", "dense.ply", "occupancy.bt", "mesh.ply"})
      QVERIFY2(fs::exists(out / f), f);

    const Evaluation ev = evaluateDirectories(out, g_mission, EvaluationParams{}, Progress::null());
    QCOMPARE(ev.trajectory.poses.size(), std::size_t(20));
    // writeTum prints 9 significant digits: <= 1e-7 m on coordinates of tens of metres.
    QVERIFY2(ev.trajectory.ate.rmse_m < 1e-5,
             qPrintable(QString::number(ev.trajectory.ate.rmse_m)));
    const SurfaceStats& above = ev.surface.above;
    QVERIFY(above.accuracy_p95_m && above.completeness_pct);
    qInfo("truth poses: mesh accuracy above p95 %.3f m mean %.3f m, completeness %.1f %%",
          *above.accuracy_p95_m, *above.accuracy_mean_m, *above.completeness_pct);
    // Without pose error the mesh error is the mapping's own: voxel centres are up to
    // v*sqrt(3)/2 = 0.07 m from the surface, plus the sensor's 2 cm noise; the product target is
    // p95 <= 0.16 m on the full mission, and a short one must meet it as well.
    QVERIFY2(*above.accuracy_p95_m < 0.16, qPrintable(QString::number(*above.accuracy_p95_m)));
    // 20 s see part of the jetty only, and the LiDAR below the deck never sees the deck's
    // top: the ceiling is what the raw points cover, i.e. the completeness of dense.ply
    // itself (same poses, same evaluation). The mesh must keep most of it. Measured with
    // the defaults: 1.00 of it here, 0.95-0.98 on the 180 s jetty (BPA and Poisson); with
    // OctoMap's prob_miss 0.4, which erodes surfaces seen at grazing angles: 0.90 here,
    // 0.63-0.77 on the 180 s jetty. 0.93 fails that erosion on this mission too.
    const fs::path cloud_only = test::scratchDir("given_traj_truth_dense");
    fs::copy_file(out / "trajectory.tum", cloud_only / "trajectory.tum");
    fs::create_hard_link(out / "dense.ply", cloud_only / "dense.ply");
    const Evaluation dense =
        evaluateDirectories(cloud_only, g_mission, EvaluationParams{}, Progress::null());
    QCOMPARE(QString::fromStdString(dense.mesh_source), QString("dense.ply"));
    const double ceiling = dense.surface.above.completeness_pct.value_or(0);
    qInfo("dense.ply covers %.1f %% of the above-water truth; the mesh %.2f of that", ceiling,
          *above.completeness_pct / ceiling);
    QVERIFY(ceiling > 5);  // the mission saw a real part of the jetty
    QVERIFY2(*above.completeness_pct >= 0.93 * ceiling,
             qPrintable(QString("%1 of %2").arg(*above.completeness_pct).arg(ceiling)));
  }

  void partialTrajectoryRejectsScansAsNoPose() {
    const fs::path dir = test::scratchDir("given_traj_half");
    std::vector<std::string> ls = lines(g_mission / "truth/trajectory.tum");
    const Trajectory full = readTum(g_mission / "truth/trajectory.tum");
    const double t_end = full.front().t + 0.5 * (full.back().t - full.front().t);
    std::vector<std::string> half;
    for (const auto& l : ls) {
      std::istringstream ss(l);
      double t = 0;
      if (l.empty() || l[0] == '#' || ((ss >> t) && t <= t_end)) half.push_back(l);
    }
    writeLines(dir / "half.tum", half);
    const ReconstructResult r =
        reconstruct(options(dir / "out", dir / "half.tum"), Progress::null());
    const auto& scans = r.report["scans"];
    const int no_pose = scans["rejected_by_reason"]["no_pose"].get<int>();
    QVERIFY2(no_pose > 0, scans.dump().c_str());
    QCOMPARE(scans["read"].get<int>(), scans["used"].get<int>() + scans["rejected"].get<int>());
    for (const auto& s : r.report["scans_detail"]) {
      const double t = s["t"].get<double>();
      // A scan has a pose exactly when the file has its time stamp.
      QCOMPARE(s["status"].get<std::string>() == "no_pose", t > t_end + 1e-3);
    }
    const Trajectory used = readTum(dir / "out/trajectory.tum");
    QVERIFY(!used.empty() && used.back().t <= t_end + 1e-3);
  }

  void badFilesAreInputErrors() {
    const fs::path dir = test::scratchDir("given_traj_bad");
    // Missing file.
    auto e = inputErrorOf(dir / "missing.tum");
    QVERIFY(e && e->file() == dir / "missing.tum");
    // Line 3 holds 7 numbers.
    std::vector<std::string> ls = lines(g_mission / "truth/trajectory.tum");
    QVERIFY(ls.size() > 5 && ls[0][0] == '#');
    std::vector<std::string> bad = ls;
    bad[2] = bad[2].substr(0, bad[2].rfind(' '));
    writeLines(dir / "short.tum", bad);
    e = inputErrorOf(dir / "short.tum");
    QVERIFY2(e && e->record() == std::uint64_t(3) &&
                 std::string(e->what()).find("line 3") != std::string::npos,
             e ? e->what() : "no error");
    // Every time stamp 1000 s late: nothing matches.
    std::vector<std::string> late;
    for (const auto& l : ls) {
      if (l[0] == '#') continue;
      std::istringstream ss(l);
      double t = 0;
      ss >> t;
      std::string rest;
      std::getline(ss, rest);
      late.push_back(std::to_string(t + 1000.0) + rest);
    }
    writeLines(dir / "late.tum", late);
    e = inputErrorOf(dir / "late.tum");
    QVERIFY2(e && std::string(e->what()).find("no pose matches") != std::string::npos,
             e ? e->what() : "no error");
    // Through the CLI: exit code 3 (bad input data).
    QCOMPARE(runCli({"reconstruct", QString::fromStdString(g_mission.string()), "--out",
                     QString::fromStdString((dir / "cli").string()), "--trajectory",
                     QString::fromStdString((dir / "short.tum").string())}),
             3);
  }

  void cacheFollowsTheFilesContent() {
    const fs::path dir = test::scratchDir("given_traj_cache");
    const std::vector<std::string> ls = lines(g_mission / "truth/trajectory.tum");
    writeLines(dir / "t.tum", ls);
    ReconstructOptions o = options(dir / "out", dir / "t.tum");
    o.params.set("mesher", "none");
    const ReconstructResult a = reconstruct(o, Progress::null());
    QVERIFY(!stage(a, "registration").cached);
    // Same content, rewritten (new mtime): cached.
    writeLines(dir / "t.tum", ls);
    const ReconstructResult b = reconstruct(o, Progress::null());
    QVERIFY(stage(b, "registration").cached && stage(b, "occupancy").cached);
    // One pose moved by 1 m: the registration and everything downstream re-run.
    std::vector<std::string> moved = ls;
    std::istringstream ss(moved[5]);
    double v[8];
    for (double& x : v) ss >> x;
    std::ostringstream l;
    l.precision(12);
    l << v[0] << ' ' << v[1] + 1.0;
    for (int k = 2; k < 8; ++k) l << ' ' << v[k];
    moved[5] = l.str();
    writeLines(dir / "t.tum", moved);
    const ReconstructResult c = reconstruct(o, Progress::null());
    QVERIFY(!stage(c, "registration").cached && !stage(c, "dense").cached &&
            !stage(c, "occupancy").cached);
    QVERIFY(stage(c, "registration").hash != stage(a, "registration").hash);
  }
};

QTEST_GUILESS_MAIN(TestGivenTrajectory)
#include "test_given_trajectory.moc"
