// The real MainWindow's Reconstruct and Layers docks under Xvfb, driven through their
// widgets: a parameter edited in the generated panel, the Reconstruct button runs the
// pipeline on a tiny simulated mission and the layers appear with what the files hold;
// Cancel during a run stops it within a second and the window stays usable; the
// occupied-threshold slider changes the drawn voxel count; the layer check boxes change
// the rendered image; `waterline INPUT --reconstruct --screenshot` saves the result.
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QListWidget>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QStandardPaths>

#include "app/gui/layers_panel.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/reconstruct_panel.hpp"
#include "app/gui/reconstruction_layers.hpp"
#include "core/common/progress.hpp"
#include "core/io/tum.hpp"
#include "core/sim/simulator.hpp"
#include "tests/common/occupancy_ramp.hpp"
#include "tests/common/test_support.hpp"
#include "tests/gui/gui_fixture.hpp"
#include "tests/widgets/viewport_test_support.hpp"
#include "widgets/cloud_layer.hpp"
#include "widgets/layer_list.hpp"
#include "widgets/mesh_layer.hpp"
#include "widgets/occupancy_layer.hpp"
#include "widgets/parameter_panel.hpp"
#include "widgets/trajectory_layer.hpp"
#include "widgets/viewport.hpp"

using wl::gui::MainWindow;
using wl::gui::ReconstructionLayers;
using wl::gui::ReconstructPanel;
using wl::test::gui::child;
using wl::test::gui::showExposed;

namespace {

QImage grab(const MainWindow& w) { return wl::test::gui::grabViewport(w); }

// Waits for MainWindow::reconstructionEnded; returns its ok flag (false on timeout too).
bool waitForEnd(QSignalSpy& ended, int timeout_ms) {
  return wl::test::gui::waitForSignal(ended, timeout_ms) && ended.last().first().toBool();
}

void setDouble(wl::widgets::ParameterPanel* panel, const char* key, double v) {
  auto* box = qobject_cast<QDoubleSpinBox*>(panel->editor(key));
  QVERIFY2(box, key);
  box->setValue(v);  // the editor's own signal path: an undoable edit
}

}  // namespace

class TestMainWindowReconstruct : public QObject {
  Q_OBJECT
 public:
  static void initMain() { wl::test::gui::prepareApplication(); }

 private slots:
  void initTestCase() {
    wl::test::gui::isolateSettings();
    mission_ = wl::test::gui::tinyJettyMission("gui_mw_mission", 11);
    out_ = wl::test::scratchDir("gui_mw_out");
  }

  void parameterEditThenReconstructShowsTheLayers() {
    MainWindow w;
    QVERIFY(showExposed(w));
    QVERIFY(w.openInput(mission_));
    auto* panel = child<ReconstructPanel>(w, "reconstructPanel");
    auto* params = child<wl::widgets::ParameterPanel>(w, "parameterPanel");
    panel->setOutputDir(out_);
    setDouble(params, "dt_s", 0.1);  // every scan of the 3 s mission
    auto* depth = qobject_cast<QSpinBox*>(params->editor("poisson_depth"));
    QVERIFY(depth);
    depth->setValue(7);
    QCOMPARE(params->parameters().getDouble("dt_s"), 0.1);
    const QImage before = grab(w);

    QSignalSpy ended(&w, &MainWindow::reconstructionEnded);
    QVERIFY(child<QPushButton>(w, "reconstructButton")->isEnabled());
    QVERIFY(!child<QPushButton>(w, "cancelButton")->isEnabled());
    QTest::mouseClick(child<QPushButton>(w, "reconstructButton"), Qt::LeftButton);
    QVERIFY(w.isReconstructing());
    QVERIFY(child<QPushButton>(w, "cancelButton")->isEnabled());
    QVERIFY(!child<QPushButton>(w, "reconstructButton")->isEnabled());
    QVERIFY2(waitForEnd(ended, 90000), qPrintable(w.lastReconstructError()));
    QCOMPARE(child<QProgressBar>(w, "reconstructProgress")->value(),
             child<QProgressBar>(w, "reconstructProgress")->maximum());

    const auto* layers = child<ReconstructionLayers>(w, "reconstructionLayers");
    const auto& r = layers->result();
    QVERIFY(r);
    qInfo() << wl::gui::summaryText(*r);
    // The run used the edited value, and the layers hold what the files hold.
    QCOMPARE(r->report["parameters"]["dt_s"].get<double>(), 0.1);
    QCOMPARE(r->report["parameters"]["poisson_depth"].get<int>(), 7);
    const std::size_t poses = wl::readTum(out_ / "trajectory.tum").size();
    QVERIFY(poses >= 20);
    QCOMPARE(layers->trajectoryLayer()->poseCount(), poses + r->rejected.size());
    QCOMPARE(layers->trajectoryLayer()->rejectedCount(), r->rejected.size());
    QCOMPARE(layers->mapLayer()->pointCount(), r->map.size());
    QVERIFY(layers->mapLayer()->pointCount() > 1000);
    QVERIFY(layers->denseLayer()->pointCount() > layers->mapLayer()->pointCount());
    if (std::filesystem::exists(out_ / "occupancy.ply"))
      QCOMPARE(layers->occupancyLayer()->voxelCount(), r->occupancy_probability.size());
    if (std::filesystem::exists(out_ / "mesh.ply")) QVERIFY(layers->meshLayer()->faceCount() > 100);
    // The list shows each filled layer enabled and checked (the map starts hidden).
    auto* list = child<wl::widgets::LayerList>(w, "layerList");
    for (auto* l : layers->layers()) {
      QListWidgetItem* item = list->item(l);
      QVERIFY(item);
      if (!l->bounds()) continue;
      QVERIFY2(item->flags() & Qt::ItemIsEnabled, qPrintable(l->name()));
      QCOMPARE(item->checkState() == Qt::Checked, l->isVisible());
    }
    QVERIFY(!child<wl::widgets::CloudLayer>(w, "scanLayer")
                 ->isVisible());  // the raw scan (sensor frame) is hidden
    const auto d = wl::test::compareImages(before, grab(w));
    qInfo() << "the reconstruction changed" << d.share_different * 100 << "% of the pixels";
    QVERIFY(d.share_different > 0.05);
  }

  void cancelStopsWithinASecondAndTheWindowStaysUsable() {
    MainWindow w;
    QVERIFY(showExposed(w));
    QVERIFY(w.openInput(mission_));
    auto* panel = child<ReconstructPanel>(w, "reconstructPanel");
    auto* params = child<wl::widgets::ParameterPanel>(w, "parameterPanel");
    panel->setOutputDir(wl::test::scratchDir("gui_mw_cancel"));  // nothing cached
    setDouble(params, "dt_s", 0.0);  // every scan, fine voxels: a long run
    setDouble(params, "voxel_m", 0.03);
    QSignalSpy ended(&w, &MainWindow::reconstructionEnded);
    QSignalSpy progress(child<wl::gui::ReconstructJob>(w, "reconstructJob"),
                        &wl::gui::ReconstructJob::progressChanged);
    QTest::mouseClick(child<QPushButton>(w, "reconstructButton"), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!progress.isEmpty(), 30000);
    QTest::qWait(300);
    QVERIFY(w.isReconstructing());
    QElapsedTimer t;
    t.start();
    QTest::mouseClick(child<QPushButton>(w, "cancelButton"), Qt::LeftButton);
    QVERIFY(!waitForEnd(ended, 5000));
    const qint64 ms = t.elapsed();
    qInfo() << "cancel took" << ms << "ms";
    QVERIFY(!ended.isEmpty());  // it ended (not a timeout) ...
    QCOMPARE(w.lastReconstructError(), MainWindow::tr("cancelled"));  // ... by the cancel
    QVERIFY2(ms < 1000, qPrintable(QString("cancel took %1 ms").arg(ms)));
    QVERIFY(!w.isReconstructing());
    QVERIFY(child<QPushButton>(w, "reconstructButton")->isEnabled());
    QVERIFY(!child<QPushButton>(w, "cancelButton")->isEnabled());

    // Usable: the view still answers and a cheap run (cached in out_) completes.
    child<wl::widgets::Viewport>(w, "viewport")->resetCamera();
    panel->setOutputDir(out_);
    setDouble(params, "dt_s", 0.1);
    setDouble(params, "voxel_m", 0.08);
    qobject_cast<QSpinBox*>(params->editor("poisson_depth"))->setValue(7);
    ended.clear();
    QTest::mouseClick(child<QPushButton>(w, "reconstructButton"), Qt::LeftButton);
    QVERIFY2(waitForEnd(ended, 90000), qPrintable(w.lastReconstructError()));
    QVERIFY(child<ReconstructionLayers>(w, "reconstructionLayers")->result());
    QVERIFY(child<ReconstructionLayers>(w, "reconstructionLayers")
                ->result()
                ->cached("registration"));  // same folder, same parameters
  }

  void thresholdSliderChangesTheVisibleVoxelCount() {
    // A result folder with a known occupancy grid written by core/occupancy's writer:
    // a 20 x 20 x 5 block of 0.1 m voxels with P rising from 0.5 to 0.97 along x.
    const auto dir = wl::test::scratchDir("gui_mw_occ");
    const wl::OccupiedVoxels v = wl::test::writeOccupancyRampResult(dir, 20, 20, 5);

    MainWindow w;
    QVERIFY(showExposed(w));
    QString error;
    QVERIFY2(w.openResult(dir, &error), qPrintable(error));
    auto* occ = child<ReconstructionLayers>(w, "reconstructionLayers")->occupancyLayer();
    QCOMPARE(occ->voxelCount(), std::size_t{2000});
    QSlider* slider = child<QSlider>(w, "occupancyThreshold");
    QVERIFY(slider->isEnabled());
    QCOMPARE(slider->value(), 50);  // the exported threshold
    QCOMPARE(occ->shownVoxelCount(), std::size_t{2000});
    // Reference: how many of the written probabilities are >= t (float, like OctoMap).
    auto expected = [&](double t) {
      return static_cast<std::size_t>(
          std::count_if(v.probability.begin(), v.probability.end(),
                        [&](float p) { return p >= static_cast<float>(t); }));
    };
    const QImage all = grab(w);
    std::size_t last = occ->shownVoxelCount();
    for (int step : {60, 75, 90, 97}) {
      slider->setValue(step);  // as a drag would
      const double t = step / 100.0;
      QCOMPARE(occ->threshold(), t);
      QCOMPARE(occ->shownVoxelCount(), expected(t));
      QVERIFY(occ->shownVoxelCount() < last);
      last = occ->shownVoxelCount();
    }
    QVERIFY(last > 0);
    // The picture follows: at 0.97 only the last column of voxels is drawn.
    const auto d = wl::test::compareImages(all, grab(w));
    qInfo() << "threshold 0.5 -> 0.97 changed" << d.share_different * 100 << "% of the pixels";
    QVERIFY(d.share_different > 0.01);
    // Below the exported threshold nothing more can show, and the panel says why.
    slider->setValue(30);
    QCOMPARE(occ->shownVoxelCount(), std::size_t{2000});
    QVERIFY(child<QLabel>(w, "occupancyNote")->text().contains("occupancy_threshold"));
  }

  void layerCheckBoxesChangeTheRenderedImage() {
    MainWindow w;
    QVERIFY(showExposed(w));
    QString error;
    QVERIFY2(w.openResult(out_, &error), qPrintable(error));  // the first test's result
    auto* list = child<wl::widgets::LayerList>(w, "layerList");
    const auto* layers = child<ReconstructionLayers>(w, "reconstructionLayers");
    // Show every filled layer, one at a time against the empty view.
    for (auto* l : layers->layers()) list->item(l)->setCheckState(Qt::Unchecked);
    list->item(child<wl::widgets::CloudLayer>(w, "scanLayer"))->setCheckState(Qt::Unchecked);
    for (auto* l : layers->layers()) QVERIFY(!l->isVisible());
    child<wl::widgets::Viewport>(w, "viewport")->resetCamera();
    const QImage empty = grab(w);
    int shown = 0;
    for (auto* l : layers->layers()) {
      if (!l->bounds()) continue;
      QListWidgetItem* item = list->item(l);
      item->setCheckState(Qt::Checked);
      QVERIFY(l->isVisible());
      const QImage on = grab(w);
      const auto d = wl::test::compareImages(empty, on);
      qInfo() << l->name() << "checked: differs on" << d.share_different * 100 << "% of the pixels";
      // The trajectory of the 3 s mission is a 1.8 m line in a 80 m scene: a few dozen
      // pixels (> 1e-4 of ~180k); the clouds, voxels and mesh cover far more (> 0.5 %).
      QVERIFY2(d.share_different > (l == layers->trajectoryLayer() ? 1e-4 : 0.005),
               qPrintable(l->name()));
      item->setCheckState(Qt::Unchecked);
      QVERIFY(!l->isVisible());
      const auto back = wl::test::compareImages(empty, grab(w));
      QVERIFY2(back.share_different < 0.0005, qPrintable(l->name()));  // unchecked: gone again
      ++shown;
    }
    QVERIFY(shown >= 3);  // map, dense, trajectory at least
  }

  // `waterline INPUT --reconstruct --screenshot` (the path of `--demo --screenshot`): the
  // picture is taken after the reconstruction was written and shows it, not the raw scan.
  void reconstructFlagScreenshotShowsTheResult() {
    const auto cache = wl::test::scratchDir("gui_mw_cache");
    const auto shots = wl::test::scratchDir("gui_mw_shots");
    auto run = [&](const QStringList& extra, const std::filesystem::path& png) {
      QProcess proc;
      QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
      env.insert("XDG_CACHE_HOME", QString::fromStdString(cache.string()));
      proc.setProcessEnvironment(env);
      proc.start(QStringLiteral(WATERLINE_BINARY_DIR "/bin/waterline"),
                 QStringList{QString::fromStdString(mission_.string()), "--screenshot",
                             QString::fromStdString(png.string()), "--window-size", "800x600"} +
                     extra);
      if (!proc.waitForFinished(120000)) return -1;
      if (proc.exitCode() != 0) qWarning() << proc.readAllStandardError().right(2000);
      return proc.exitCode();
    };
    QCOMPARE(run({}, shots / "raw.png"), 0);
    QCOMPARE(run({"--reconstruct"}, shots / "result.png"), 0);
    std::filesystem::path report;
    for (const auto& e : std::filesystem::directory_iterator(cache / "waterline" / "gui-results"))
      if (std::filesystem::exists(e.path() / "report.json")) report = e.path() / "report.json";
    QVERIFY2(!report.empty(), "no report.json under gui-results");
    QVERIFY(std::filesystem::last_write_time(shots / "result.png") >=
            std::filesystem::last_write_time(report));
    const QImage raw(QString::fromStdString((shots / "raw.png").string()));
    const QImage result(QString::fromStdString((shots / "result.png").string()));
    QVERIFY(!raw.isNull() && !result.isNull());
    const auto d = wl::test::compareImages(raw, result);
    qInfo() << "--reconstruct screenshot differs from the raw-scan one on"
            << d.share_different * 100 << "% of the pixels";
    QVERIFY(d.share_different > 0.02);
  }

 private:
  std::filesystem::path mission_, out_;
};

QTEST_MAIN(TestMainWindowReconstruct)
#include "test_main_window_reconstruct.moc"
