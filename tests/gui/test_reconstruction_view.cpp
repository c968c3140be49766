// ReconstructJob on a tiny simulated jetty mission (3 s, core/sim): it runs core/pipeline
// in a worker, results come back to the GUI thread read from the contract's output files,
// a changed parameter re-runs only the stages it made stale, Cancel stops within a second,
// and rejected scans are drawn red on the trajectory at their interpolated position.
// (occupancy.ply's reader: tests/occupancy/test_occupancy_export.cpp.)
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QStandardPaths>
#include <fstream>
#include <memory>

#include "app/gui/reconstruct_job.hpp"
#include "app/gui/reconstruction_layers.hpp"
#include "core/common/error.hpp"
#include "core/common/progress.hpp"
#include "core/io/ply.hpp"
#include "core/io/tum.hpp"
#include "core/occupancy/occupancy_export.hpp"
#include "core/pipeline/pipeline.hpp"
#include "tests/common/test_support.hpp"
#include "tests/gui/gui_fixture.hpp"
#include "tests/widgets/viewport_test_support.hpp"
#include "widgets/trajectory_layer.hpp"
#include "widgets/viewport.hpp"

using wl::gui::ReconstructionResult;
using wl::gui::ReconstructJob;
using wl::gui::ReconstructRequest;
using ResultPtr = std::shared_ptr<const ReconstructionResult>;
Q_DECLARE_METATYPE(ResultPtr)

namespace {

// Runs the job to its end; returns the result (null on failure or cancel).
ResultPtr runJob(ReconstructJob& job, const ReconstructRequest& r, int timeout_ms = 120000) {
  QSignalSpy done(&job, &ReconstructJob::finished);
  QSignalSpy failed(&job, &ReconstructJob::failed);
  if (!job.start(r)) return nullptr;
  QElapsedTimer t;
  t.start();
  while (done.isEmpty() && failed.isEmpty() && t.elapsed() < timeout_ms) QTest::qWait(50);
  if (!failed.isEmpty()) qWarning() << "job failed:" << failed.first().first().toString();
  if (done.isEmpty()) return nullptr;
  return done.first().first().value<ResultPtr>();
}

bool pipelineHas(const std::string& stage) {
  const wl::Pipeline p;
  for (const auto& s : p.stages())
    if (s->name() == stage) return true;
  return false;
}

std::size_t countAtLeast(const std::vector<float>& p, double t) {
  const auto tf = static_cast<float>(t);
  return static_cast<std::size_t>(
      std::count_if(p.begin(), p.end(), [&](float v) { return v >= tf; }));
}

}  // namespace

class TestReconstructionView : public QObject {
  Q_OBJECT
 public:
  static void initMain() { wl::test::gui::prepareApplication(); }

 private slots:
  void initTestCase() {
    qRegisterMetaType<ResultPtr>();
    wl::test::gui::isolateSettings();
    mission_ = wl::test::gui::tinyJettyMission("gui_job_mission", 7);
    out_ = wl::test::scratchDir("gui_job_out");
  }

  void jobLoadsTheOutputFilesAndReusesFreshStages() {
    ReconstructJob job;
    ReconstructRequest r;
    r.input = mission_;
    r.out_dir = out_;
    r.params.set("dt_s", 0.1);  // every scan of the 3 s mission
    r.params.set("poisson_depth", 7);
    QSignalSpy progress(&job, &ReconstructJob::progressChanged);
    QElapsedTimer t;
    t.start();
    const ResultPtr first = runJob(job, r);
    QVERIFY(first);
    qInfo() << "first run" << t.elapsed() << "ms:" << wl::gui::summaryText(*first);
    QVERIFY(!progress.isEmpty());
    for (const auto& s : first->stages) QVERIFY2(!s.cached, s.name.c_str());  // a fresh folder
    // What the GUI holds is what the files hold (reference: core/io's readers).
    QCOMPARE(first->trajectory.size(), wl::readTum(out_ / "trajectory.tum").size());
    QVERIFY(first->trajectory.size() >= 20);  // 30 scans at 10 Hz, a few may be rejected
    QCOMPARE(first->map.size(), wl::readPlyCloud(out_ / "map.ply").size());
    QCOMPARE(first->dense_points_in_file, wl::readPlyCloud(out_ / "dense.ply").size());
    QVERIFY(first->dense_points_in_file > first->map.size());
    QCOMPARE(first->trajectory.size() + first->rejected.size(),
             first->report["scans"]["read"].get<std::size_t>());
    // Every output the report lists was loaded, and nothing else.
    std::vector<std::string> outputs = first->report["outputs"].get<std::vector<std::string>>();
    outputs.push_back("report.json");
    for (const auto& f : outputs) {
      if (f == "occupancy.bt") continue;  // OctoMap's tree: not drawn (occupancy.ply is)
      QVERIFY2(std::find(first->files.begin(), first->files.end(), f) != first->files.end(),
               f.c_str());
    }
    if (pipelineHas("occupancy_export")) {
      QVERIFY(first->hasOccupancy());
      QCOMPARE(first->occupancy_probability.size(),
               wl::readPlyCloud(out_ / "occupancy.ply").size());
      QCOMPARE(first->voxel_size_m, 0.08);
      for (float p : first->occupancy_probability) QVERIFY(p >= 0.5f && p <= 1.0f);
    }
    if (pipelineHas("mesh")) {
      QVERIFY(first->mesh);
      QCOMPARE(first->mesh->faceCount(), wl::readPlyMesh(out_ / "mesh.ply").faceCount());
    }

    // dense_max_range_m changed: the registration comes from the cache, dense runs.
    r.params.set("dense_max_range_m", 40.0);
    const ResultPtr second = runJob(job, r);
    QVERIFY(second);
    QVERIFY(second->cached("registration"));
    QVERIFY(second->ran("dense"));
    QCOMPARE(second->trajectory.size(), first->trajectory.size());

    if (pipelineHas("occupancy_export")) {
      // Threshold changed: only the export (and the mesh) run; fusion and ICP are cached.
      r.params.set("occupancy_threshold", 0.7);
      t.restart();
      const ResultPtr third = runJob(job, r);
      QVERIFY(third);
      qInfo() << "threshold-only run" << t.elapsed() << "ms:" << wl::gui::summaryText(*third);
      for (const char* s : {"registration", "dense", "occupancy"}) QVERIFY2(third->cached(s), s);
      QVERIFY(third->ran("occupancy_export"));
      QCOMPARE(third->occupancy_threshold, 0.7);
      // The exported set at 0.7 is the 0.5 set filtered at 0.7 (the same fused tree).
      QCOMPARE(third->occupancy_probability.size(),
               countAtLeast(second->occupancy_probability, 0.7));
      QVERIFY(third->occupancy_probability.size() < second->occupancy_probability.size());
    }
  }

  void cancelStopsWithinASecond() {
    ReconstructJob job;
    ReconstructRequest r;
    r.input = mission_;
    r.out_dir = wl::test::scratchDir("gui_job_cancel");
    r.params.set("dt_s", 0.0);  // every scan: a longer job
    r.params.set("voxel_m", 0.03);
    QSignalSpy progress(&job, &ReconstructJob::progressChanged);
    QSignalSpy cancelled(&job, &ReconstructJob::cancelled);
    QSignalSpy finished(&job, &ReconstructJob::finished);
    QVERIFY(job.start(r));
    QVERIFY(job.isRunning());
    QTRY_VERIFY_WITH_TIMEOUT(!progress.isEmpty(), 30000);
    QTest::qWait(200);
    QElapsedTimer t;
    t.start();
    job.cancel();
    QTRY_VERIFY_WITH_TIMEOUT(!cancelled.isEmpty() || !finished.isEmpty(), 5000);
    const qint64 ms = t.elapsed();
    qInfo() << "cancel took" << ms << "ms";
    QVERIFY2(finished.isEmpty(), "the job finished before it could be cancelled");
    QVERIFY2(ms < 1000, qPrintable(QString("cancel took %1 ms").arg(ms)));
    QVERIFY(!job.isRunning());
  }

  void rejectedScansAreRedAtTheirInterpolatedPose() {
    // A result folder by hand: 4 poses along x at t = 0..3 s, scan at t = 2.5 s rejected.
    const auto dir = wl::test::scratchDir("gui_job_rejected");
    wl::Trajectory traj;
    for (int i = 0; i < 4; ++i) {
      wl::Pose p = wl::Pose::Identity();
      p.translation() = Eigen::Vector3d(-1.5 + i, 0, 0);
      traj.push_back({static_cast<double>(i), p});
    }
    wl::writeTum(dir / "trajectory.tum", traj);
    {
      nlohmann::json report;
      report["parameters"] = {{"voxel_m", 0.1}, {"occupancy_threshold", 0.5}};
      report["scans_detail"] = nlohmann::json::array();
      for (int i = 0; i < 5; ++i) {
        const double t = i < 3 ? i : (i == 3 ? 2.5 : 3.0);
        report["scans_detail"].push_back(
            {{"index", i}, {"t", t}, {"status", i == 3 ? "low_goodness" : "used"}});
      }
      std::ofstream(dir / "report.json") << report.dump(1);
    }
    const ReconstructionResult r =
        wl::gui::loadReconstructionResult(dir, 1000, wl::Progress::null());
    QCOMPARE(r.rejected.size(), std::size_t{1});
    QCOMPARE(r.rejected[0].reason, std::string("low_goodness"));
    QCOMPARE(r.rejected_poses.size(), std::size_t{1});
    QVERIFY((r.rejected_poses[0].pose.translation() - Eigen::Vector3d(1.0, 0, 0)).norm() < 1e-9);

    wl::widgets::Viewport v;
    QVERIFY(wl::test::gui::showExposed(v, QSize(480, 360)));
    wl::gui::ReconstructionLayers layers(&v);
    layers.show(std::make_shared<ReconstructionResult>(r));
    QCOMPARE(layers.trajectoryLayer()->rejectedCount(), std::size_t{1});
    QCOMPARE(layers.trajectoryLayer()->poseCount(), std::size_t{5});
    layers.trajectoryLayer()->setMarkerRadius(0.12);
    constexpr double kHalf = 2.0;
    wl::test::setTopDownCamera(v, kHalf);
    QTest::qWait(50);
    v.update();
    const QImage img = v.grabFramebuffer();
    const QColor at_rejected =
        wl::test::brightestNear(img, wl::test::projectTopDown(img, kHalf, 1.0, 0.0), 3);
    const QColor at_used =
        wl::test::brightestNear(img, wl::test::projectTopDown(img, kHalf, -0.5, 0.0), 3);
    qInfo() << "at the rejected scan" << at_rejected << "at a used pose" << at_used;
    // Red marker (0.9, 0.1, 0.1) shaded: red dominates; the line there is orange (1, 0.55, 0.1).
    QVERIFY(at_rejected.red() > 100 && at_rejected.red() > 2 * at_rejected.green());
    QVERIFY(at_used.green() > at_used.red() / 3);  // no red marker at a used pose
  }

 private:
  std::filesystem::path mission_, out_;
};

QTEST_MAIN(TestReconstructionView)
#include "test_reconstruction_view.moc"
