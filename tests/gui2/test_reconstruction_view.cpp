// ReconstructJob on a tiny simulated jetty mission (3 s, core/sim): results come back to
// the GUI thread, a changed parameter re-runs only the stages it made stale, Cancel stops
// within a second; the map, dense, trajectory, occupancy and mesh layers draw it; the
// occupancy threshold re-filters the shown voxels without running anything.
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QStandardPaths>
#include <memory>

#include "app/gui/reconstruct_job.hpp"
#include "core/common/progress.hpp"
#include "core/sim/simulator.hpp"
#include "tests/common/test_support.hpp"
#include "tests/widgets/viewport_test_support.hpp"
#include "widgets/cloud_layer.hpp"
#include "widgets/mesh_layer.hpp"
#include "widgets/occupancy_layer.hpp"
#include "widgets/surface_format.hpp"
#include "widgets/trajectory_layer.hpp"
#include "widgets/viewport.hpp"

using wl::gui::ReconstructionResult;
using wl::gui::ReconstructJob;
using wl::gui::ReconstructRequest;
using ResultPtr = std::shared_ptr<const ReconstructionResult>;
Q_DECLARE_METATYPE(ResultPtr)

namespace {

QImage render(wl::widgets::Viewport& v) {
  v.update();
  return v.grabFramebuffer();
}

// Runs the job to its end; returns the result (null on failure or cancel).
ResultPtr runJob(ReconstructJob& job, const ReconstructRequest& r, int timeout_ms = 240000) {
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

std::size_t countAtLeast(const std::vector<float>& p, double t) {
  // In float, like the layer: a voxel hit once has P = prob_hit = 0.7f exactly, and OctoMap
  // calls it occupied at threshold 0.7 (log-odds compared with >=).
  const auto tf = static_cast<float>(t);
  return static_cast<std::size_t>(std::count_if(p.begin(), p.end(), [&](float v) { return v >= tf; }));
}

}  // namespace

class TestReconstructionView : public QObject {
  Q_OBJECT
 public:
  static void initMain() { wl::widgets::setDefaultSurfaceFormat(); }

 private slots:
  void initTestCase() {
    qRegisterMetaType<ResultPtr>();
    QStandardPaths::setTestModeEnabled(true);
    mission_ = wl::test::scratchDir("gui2_mission") / "jetty3";
    wl::sim::SimOptions o;
    o.scene = "jetty";
    o.duration_s = 3;
    o.seed = 7;
    o.sonar = false;
    o.out = mission_;
    wl::sim::simulateMission(o, wl::Progress::null());
    out_ = wl::test::scratchDir("gui2_out");
  }

  void jobDeliversEveryResultAndReusesFreshStages() {
    ReconstructJob job;
    ReconstructRequest r;
    r.input = mission_;
    r.out_dir = out_;
    r.params.set("poisson_depth", 8);
    r.params.set("dt_s", 0.1);  // every scan (the registration of a 3 s mission at dt = 1 s rejects most)
    QSignalSpy progress(&job, &ReconstructJob::progressChanged);
    const ResultPtr first = runJob(job, r);
    QVERIFY(first);
    QVERIFY(!progress.isEmpty());
    qInfo() << "poses" << first->trajectory.size() << "rejected" << first->rejected.size() << "map"
            << first->map.size() << "dense" << first->dense.size() << "voxels"
            << first->occupancy_probability.size() << "mesh faces"
            << (first->mesh ? first->mesh->faceCount() : 0);
    for (const auto& rec : first->rejected) qInfo() << "rejected scan" << rec.index << wl::scanStatusName(rec.status);
    QVERIFY(first->trajectory.size() + first->rejected.size() >= 3);  // 3 s at dt = 1 s
    QVERIFY(first->trajectory.size() >= 2);
    QVERIFY(first->map.size() > 1000);
    QVERIFY(first->dense.size() > first->map.size());
    QVERIFY(!first->occupancy_probability.empty());
    QCOMPARE(first->occupancy_centres.size(), first->occupancy_probability.size());
    QCOMPARE(first->voxel_size_m, 0.08);
    QVERIFY(first->mesh && first->mesh->faceCount() > 100);
    for (const char* s : {"registration", "dense", "occupancy", "mesh"}) QVERIFY2(first->ran(s), s);
    // Every delivered voxel is at or above the floor, which is below the threshold.
    QVERIFY(first->occupancy_floor <= first->occupancy_threshold);
    for (float p : first->occupancy_probability) QVERIFY(p >= first->occupancy_floor - 1e-6);

    // Mesher changed: only the mesh is stale.
    r.params.set("mesher", "bpa");
    const ResultPtr second = runJob(job, r);
    QVERIFY(second);
    for (const char* s : {"registration", "dense", "occupancy"}) QVERIFY2(!second->ran(s), s);
    QVERIFY(second->ran("mesh"));
    QCOMPARE(second->trajectory.size(), first->trajectory.size());
    QCOMPARE(second->occupancy_probability, first->occupancy_probability);

    // Cell size changed: registration and everything downstream run again.
    r.params.set("cell_size_m", 0.25);
    const ResultPtr third = runJob(job, r);
    QVERIFY(third);
    for (const char* s : {"registration", "dense", "occupancy", "mesh"}) QVERIFY2(third->ran(s), s);
    result_ = third;
  }

  void cancelStopsWithinASecond() {
    ReconstructJob job;
    ReconstructRequest r;
    r.input = mission_;
    r.out_dir = wl::test::scratchDir("gui2_cancel");
    r.params.set("dt_s", 0.0);     // every scan: a longer job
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

  void layersDrawTheResult() {
    QVERIFY(result_);
    wl::widgets::Viewport v;
    v.resize(480, 360);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    auto* map = new wl::widgets::CloudLayer("map");
    auto* dense = new wl::widgets::CloudLayer("dense");
    auto* traj = new wl::widgets::TrajectoryLayer("trajectory");
    auto* occ = new wl::widgets::OccupancyLayer("occupancy");
    auto* mesh = new wl::widgets::MeshLayer("mesh");
    map->setCloud(result_->map);
    dense->setCloud(result_->dense);
    std::vector<std::size_t> marked;
    traj->setTrajectory(result_->trajectoryWithRejected(&marked), marked);
    QCOMPARE(traj->rejectedCount(), result_->rejected.size());
    occ->setVoxels(result_->occupancy_centres, result_->occupancy_probability, result_->voxel_size_m);
    QVERIFY(result_->mesh);
    mesh->setMesh(*result_->mesh);
    QCOMPARE(mesh->faceCount(), result_->mesh->faceCount());
    const QList<wl::widgets::Layer*> all{map, dense, traj, occ, mesh};
    for (auto* l : all) {
      l->setVisible(false);
      v.addLayer(l);
    }
    v.resetCamera();  // no visible layer: VTK's own bounds
    const QImage empty = render(v);
    for (auto* l : all) {
      l->setVisible(true);
      v.resetCamera();
      const QImage img = render(v);
      const auto d = wl::test::compareImages(empty, img);
      qInfo() << l->name() << "differs from the empty view on" << d.share_different * 100 << "% of pixels";
      // The trajectory is a thin line: a few hundred pixels; the others cover much more.
      QVERIFY2(d.share_different > (l == traj ? 0.0005 : 0.01), qPrintable(l->name()));
      l->setVisible(false);
    }
  }

  void thresholdRefiltersWithoutFusion() {
    QVERIFY(result_);
    wl::widgets::OccupancyLayer occ("occupancy");
    occ.setVoxels(result_->occupancy_centres, result_->occupancy_probability, result_->voxel_size_m);
    QSignalSpy changed(&occ, &wl::widgets::Layer::changed);
    const auto& p = result_->occupancy_probability;
    for (double t : {0.7, 0.9, 0.6, 0.5}) {
      occ.setThreshold(t);
      // Reference: the voxels OctoMap's isNodeOccupied would call occupied (P >= t).
      QCOMPARE(occ.shownVoxelCount(), countAtLeast(p, t));
    }
    QVERIFY(countAtLeast(p, 0.9) < countAtLeast(p, 0.5));  // the threshold matters here
    QCOMPARE(changed.count(), 4);
    QCOMPARE(occ.voxelCount(), p.size());  // nothing was re-fused: the same voxels
  }

 private:
  std::filesystem::path mission_, out_;
  ResultPtr result_;
};

QTEST_MAIN(TestReconstructionView)
#include "test_reconstruction_view.moc"
