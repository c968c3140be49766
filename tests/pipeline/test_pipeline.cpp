// core/pipeline: the staged reconstruction on a synthetic scan folder: outputs and
// report.json keys (docs/contract.md), trajectory accuracy, stage caching (a second run skips
// registration; a changed occupancy threshold re-runs only what depends on it),
// cancellation within a second without half-written outputs, sweep.json, and the plan of
// the next run (which stages it re-uses).
#include <QtTest/QtTest>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <thread>

#include "core/common/error.hpp"
#include "core/eval/trajectory_difference.hpp"
#include "core/io/ply.hpp"
#include "core/io/tum.hpp"
#include "core/pipeline/pipeline.hpp"
#include "core/pipeline/registration_stage.hpp"
#include "core/pipeline/sweep.hpp"
#include "tests/common/synthetic_scene.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;
namespace fs = std::filesystem;

namespace {

const StageRecord& stageOf(const ReconstructResult& r, const std::string& name) {
  for (const auto& s : r.stages)
    if (s.name == name) return s;
  throw Error("stage " + name + " missing");
}

// The occupancy and mesh stages run in offline mode too; they are tested in
// test_occupancy_mesh.cpp, so keep them cheap here (coarse voxels, short rays, no mesh).
void cheapLaterStages(ParameterSet& p) {
  p.set("voxel_m", 0.5);
  p.set("max_range_m", 5.0);
  p.set("mesher", "none");
}

bool noTempFiles(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return false;
  return true;
}

}  // namespace

class TestPipeline : public QObject {
  Q_OBJECT
  fs::path scans_;
  Trajectory truth_;

 private slots:
  void initTestCase() {
    scans_ = test::scratchDir("pipeline_scans");
    truth_ = test::writeSyntheticFolder(scans_, 151, {40, 41}, 25.0f);  // 15 s, two sky scans
  }

  void offlineOutputsAndReport() {
    const fs::path out = test::scratchDir("pipeline_offline");
    ReconstructOptions o;
    o.input = scans_;
    o.out_dir = out;
    o.mode = ReconstructMode::Offline;
    cheapLaterStages(o.params);
    const ReconstructResult r = reconstruct(o, Progress::null());
    for (const char* f : {"trajectory.tum", "map.ply", "dense.ply", "report.json"})
      QVERIFY2(fs::exists(out / f), f);
    QVERIFY(noTempFiles(out));
    const auto& rep = r.report;
    // docs/contract.md keys.
    QVERIFY(rep["stages"]["registration"]["wall_s"].is_number());
    QVERIFY(rep["stages"]["dense"]["wall_s"].is_number());
    QVERIFY(rep["peak_rss_mb"].get<double>() > 1);
    // Bootstrap (bootstrap_s = 1 s): 0..9 every scan, then the dt grid 10, 20, ..., 150,
    // with the sky scans 40, 41 rejected and 42 taken next: 10 + 3 + 3 + 11 = 27 read.
    QCOMPARE(rep["scans"]["read"].get<int>(), 27);
    QCOMPARE(rep["scans"]["used"].get<int>(), 25);
    QCOMPARE(rep["scans"]["rejected"].get<int>(), 2);
    QCOMPARE(rep["scans"]["rejected_by_reason"]["too_few_points"].get<int>(), 2);
    QVERIFY(rep["icp"]["goodness_mean"].get<double>() > 0.5);
    QVERIFY(rep["icp"]["iterations_mean"].get<double>() >= 1);
    QCOMPARE(rep["scans_detail"].size(), std::size_t{27});
    QCOMPARE(rep["scans_detail"][13]["status"].get<std::string>(), std::string("too_few_points"));
    // A registered scan's map-frame correction has the length of correction_m, and its
    // least constrained direction is a unit vector (this corridor constrains every one).
    int registered = 0;
    for (const auto& d : rep["scans_detail"]) {
      if (!d["registered"].get<bool>()) continue;
      ++registered;
      const auto c = d["correction_xyz_m"].get<std::vector<double>>();
      const auto a = d["free_axis"].get<std::vector<double>>();
      QCOMPARE(c.size(), std::size_t{3});
      QVERIFY(std::abs(std::hypot(c[0], c[1], c[2]) - d["correction_m"].get<double>()) < 1e-9);
      if (d["degeneracy"].get<double>() > 0)
        QVERIFY(std::abs(std::hypot(a[0], a[1], a[2]) - 1.0) < 1e-6);
    }
    QVERIFY(registered > 20);
    QCOMPARE(rep["parameters"]["cell_size_m"].get<double>(), 0.18);
    // Trajectory in the first scan's frame, within 0.1 m of the truth (18 m path).
    const Trajectory est = readTum(out / "trajectory.tum");
    QCOMPARE(est.size(), std::size_t{25});
    for (const auto& p : est) {
      const Pose t = test::truePose(0).inverse() * test::truePose(p.t);
      QVERIFY2((p.pose.translation() - t.translation()).norm() < 0.1,
               qPrintable(QString::number(p.t)));
    }
    // dense.ply: every raw return of the used scans (all within dense_max_range_m).
    const PointCloud dense = readPlyCloud(out / "dense.ply");
    QCOMPARE(static_cast<std::uint64_t>(dense.size()),
             rep["stages"]["dense"]["points"].get<std::uint64_t>());
    const ScanSequence seq = ScanSequence::open(scans_);
    std::size_t expected = 0;
    for (const auto& d : rep["scans_detail"])
      if (d["used"].get<bool>()) expected += seq.load(d["index"].get<std::size_t>()).size();
    QCOMPARE(dense.size(), expected);
  }

  void cachingSkipsUnchangedStages() {
    const fs::path out = test::scratchDir("pipeline_cache");
    const Pipeline pl;
    ReconstructOptions o;
    o.input = scans_;
    o.out_dir = out;
    cheapLaterStages(o.params);
    const ReconstructResult a = pl.run(o, Progress::null());
    QVERIFY(!stageOf(a, "registration").cached && !stageOf(a, "occupancy_export").cached);
    // Same parameters: nothing runs.
    const ReconstructResult b = pl.run(o, Progress::null());
    for (const char* s : {"registration", "refinement", "dense", "occupancy", "occupancy_export"})
      QVERIFY2(stageOf(b, s).cached, s);
    QVERIFY(b.report["stages"]["registration"]["cached"].get<bool>());
    QCOMPARE(b.report["scans"]["used"], a.report["scans"]["used"]);  // report from the cache
    // A changed occupancy threshold re-runs only the stage that reads it, and its output
    // follows: occupancy.bt and occupancy.ply now hold the voxels at or above 0.65.
    o.params.set("occupancy_threshold", 0.65);
    const ReconstructResult c = pl.run(o, Progress::null());
    for (const char* s : {"registration", "refinement", "dense", "occupancy"})
      QVERIFY2(stageOf(c, s).cached, s);
    QVERIFY(!stageOf(c, "occupancy_export").cached);
    QCOMPARE(c.report["stages"]["occupancy_export"]["threshold"].get<double>(), 0.65);
    QVERIFY(c.report["stages"]["occupancy_export"]["occupied_voxels"].get<std::size_t>() <=
            a.report["stages"]["occupancy_export"]["occupied_voxels"].get<std::size_t>());
    QVERIFY(c.report["stages"]["occupancy_export"]["probability_min"].get<double>() >= 0.65);
    // A changed cell size re-runs registration and everything after it.
    o.params.set("cell_size_m", 0.3);
    const ReconstructResult d = pl.run(o, Progress::null());
    QVERIFY(!stageOf(d, "registration").cached && !stageOf(d, "dense").cached);
    // Online mode: dense.ply of the earlier run is removed, never mixed in.
    o.mode = ReconstructMode::Online;
    pl.run(o, Progress::null());
    QVERIFY(!fs::exists(out / "dense.ply") && fs::exists(out / "trajectory.tum"));
    QVERIFY(noTempFiles(out));
  }

  void planSaysWhatTheNextRunReuses() {
    // Pipeline::plan computes the hashes run() uses, without running: after a run every
    // stage is cached under the hash it ran with; a new threshold leaves the export (and what
    // would follow it) uncached, and setting it back finds the cached result again.
    const fs::path out = test::scratchDir("pipeline_plan");
    const Pipeline pl;
    ReconstructOptions o;
    o.input = scans_;
    o.out_dir = out;
    cheapLaterStages(o.params);  // no mesh stage: the export is the last
    const ScanSequence seq = ScanSequence::open(scans_);
    for (const StagePlan& s : pl.plan(o, seq)) QVERIFY2(!s.cached, s.name.c_str());
    const ReconstructResult a = pl.run(o, Progress::null());
    std::vector<StagePlan> plan = pl.plan(o, seq);
    QCOMPARE(plan.size(), a.stages.size());
    for (std::size_t i = 0; i < plan.size(); ++i) {
      QCOMPARE(plan[i].name, a.stages[i].name);
      QCOMPARE(plan[i].hash, a.stages[i].hash);
      QVERIFY2(plan[i].cached, plan[i].name.c_str());
    }
    o.params.set("occupancy_threshold", 0.7);
    plan = pl.plan(o, seq);
    for (const StagePlan& s : plan) {
      QVERIFY2(s.cached == (s.name != "occupancy_export"), s.name.c_str());
    }
    o.use_cache = false;
    for (const StagePlan& s : pl.plan(o, seq)) QVERIFY(!s.cached);
    o.use_cache = true;
    o.params.set("occupancy_threshold", 0.5);
    for (const StagePlan& s : pl.plan(o, seq)) QVERIFY2(s.cached, s.name.c_str());
  }

  void refusesTwoStagesOfOneName() {
    // Two stages of one name would share a cache key and overwrite each other's records.
    auto stages = defaultStages();
    auto more = defaultStages();
    stages.push_back(std::move(more.front()));
    bool refused = false;
    try {
      const Pipeline pl(std::move(stages));
    } catch (const Error& e) {
      refused = std::string(e.what()).find("registration") != std::string::npos;
    }
    QVERIFY(refused);
  }

  void cancellationStopsQuicklyAndLeavesNoPartialFile() {
    for (const std::string when : {"registration", "dense"}) {
      const fs::path out = test::scratchDir("pipeline_cancel_" + when);
      ReconstructOptions o;
      o.input = scans_;
      o.out_dir = out;
      o.params.set("dt_s", 0.0);                 // every scan: long enough to cancel in the middle
      o.params.set("refine_trajectory", false);  // not what is tested: 3 passes over 151 map scans
      Progress progress;
      std::atomic<bool> asked{false};
      std::chrono::steady_clock::time_point t_cancel;
      progress.setCallback([&](const std::string& stage, double f, const std::string&) {
        if (!asked && stage == when && f > 0.3) {
          asked = true;
          t_cancel = std::chrono::steady_clock::now();
          std::thread([&progress] { progress.cancel(); }).detach();  // as a GUI button would
        }
      });
      bool cancelled = false;
      try {
        reconstruct(o, progress);
      } catch (const CancelledError&) {
        cancelled = true;
      }
      QVERIFY2(cancelled, when.c_str());
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t_cancel).count();
      QVERIFY2(s < 1.0, qPrintable(QString("stopped %1 s after cancel").arg(s)));
      QVERIFY(noTempFiles(out));
      QVERIFY(!fs::exists(out / "report.json"));
      QVERIFY(!fs::exists(out / "dense.ply"));
      if (when == "registration")
        QVERIFY(!fs::exists(out / "trajectory.tum"));
      else
        QVERIFY(readTum(out / "trajectory.tum").size() > 100);  // registration finished whole
    }
  }

  void sweepReportsConvergence() {
    const fs::path out = test::scratchDir("pipeline_sweep");
    SweepOptions o;
    o.input = scans_;
    o.out_dir = out;
    o.dt_s = {1.0, 0.5, 0.2};
    o.cell_size_m = {0.18};
    const auto j = runSweep(o, Progress::null());
    QVERIFY(fs::exists(out / "sweep.json"));
    QCOMPARE(j["runs"].size(), std::size_t{3});
    // A finer dt uses more scans (15 s at dt 1, 0.5, 0.2: ~16, ~31, ~76 with the bootstrap).
    std::map<double, std::size_t> used;
    for (const auto& r : j["runs"])
      used[r["dt_s"].get<double>()] = r["scans_used"].get<std::size_t>();
    QVERIFY2(used[0.2] > used[0.5] && used[0.5] > used[1.0], j.dump().c_str());
    QVERIFY(used[1.0] >= 14);
    for (const auto& r : j["runs"]) {
      QVERIFY(r["wall_s"].get<double>() > 0);
      const double diff = r["diff_to_finest_dt"]["rms_m"].get<double>();
      if (r["dt_s"].get<double>() == 0.2)
        QCOMPARE(diff, 0.0);
      else
        QVERIFY2(diff < 0.1 && r["diff_to_finest_dt"]["common_poses"].get<int>() > 10,
                 qPrintable(QString::number(diff)));
      QVERIFY(fs::exists(out / r["trajectory"].get<std::string>()));
    }
    // The comparison itself: a copy moved by a known offset differs by exactly it.
    std::string finest_file;
    for (const auto& r : j["runs"])
      if (r["dt_s"].get<double>() == 0.2) finest_file = r["trajectory"].get<std::string>();
    const Trajectory finest = readTum(out / finest_file);
    Trajectory moved = finest;
    for (auto& p : moved) p.pose.translation() += Eigen::Vector3d(0.3, -0.4, 0.0);
    const TrajectoryDifference d = trajectoryDifference(moved, finest);
    QCOMPARE(d.common, finest.size());
    QVERIFY(std::abs(d.rms_m - 0.5) < 1e-9 && std::abs(d.max_m - 0.5) < 1e-9);
    QVERIFY(d.rms_deg < 1e-6);
    // Impossible values are usage errors naming the parameter.
    o.dt_s = {-1};
    bool usage = false;
    try {
      runSweep(o, Progress::null());
    } catch (const UsageError& e) {
      usage = std::string(e.what()).find("dt_s") != std::string::npos;
    }
    QVERIFY(usage);
  }
};

QTEST_APPLESS_MAIN(TestPipeline)
#include "test_pipeline.moc"
