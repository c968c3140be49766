// The Extrinsics dock driven through the real window under Xvfb, on a combined
// reconstruction of the 12 s sonar jetty (tests/common/sim_mission.hpp): without a result
// it says why it is disabled; on the combined result it starts from the mission's
// extrinsics (the parameters leave them unset) and its layer holds exactly what the core
// Reprojector gives for them; a drag of the x slider (pressed, moved, released: one undo
// step) moves every placed detection by 0.1 m along the LiDAR's x axis of its ping and
// changes the score, which equals the core's consistency score; undo puts the points and
// the values back; B stored, then edited, gives two scores; Apply writes the parameters,
// records a "hand" history entry and makes the sonar stage stale, and undo of Apply takes
// both back.
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QUndoStack>
#include <QtTest>
#include <cmath>

#include "app/gui/extrinsics_panel.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/project_document.hpp"
#include "app/gui/reconstruct_panel.hpp"
#include "app/gui/reconstruction_layers.hpp"
#include "app/gui/refine_job.hpp"
#include "app/gui/stage_status.hpp"
#include "core/io/mission.hpp"
#include "core/pipeline/calibration_run.hpp"
#include "core/pipeline/pipeline.hpp"
#include "core/sonar/consistency.hpp"
#include "core/sonar/reprojection.hpp"
#include "tests/common/sim_mission.hpp"
#include "tests/gui/gui_fixture.hpp"
#include "widgets/cloud_layer.hpp"
#include "widgets/parameter_panel.hpp"

namespace fs = std::filesystem;
using wl::gui::ExtrinsicsPanel;
using wl::gui::MainWindow;
using wl::test::gui::child;
using wl::test::gui::showExposed;

namespace {

// The layer's points against the expected ones: the largest distance over finite points,
// and whether the NaNs (pings without a pose) are the same.
double maxDistance(const wl::widgets::CloudLayer& layer, const std::vector<Eigen::Vector3f>& want,
                   bool* same_nans) {
  *same_nans = layer.pointCount() == want.size();
  double worst = 0;
  for (std::size_t i = 0; i < want.size() && *same_nans; ++i) {
    const Eigen::Vector3f p = layer.pointAt(i);
    if (p.allFinite() != want[i].allFinite()) *same_nans = false;
    if (p.allFinite()) worst = std::max(worst, static_cast<double>((p - want[i]).norm()));
  }
  return worst;
}

wl::sonar::Extrinsics missionExtrinsics(const fs::path& mission) {
  const wl::Mission m = wl::readMission(mission);
  wl::sonar::Extrinsics e;
  e.translation_m = m.sonar_to_lidar.translation();
  e.rpy_deg = wl::rpyDegFromRotation(m.sonar_to_lidar.linear());
  return e;
}

}  // namespace

class TestExtrinsicsPanel : public QObject {
  Q_OBJECT
 public:
  static void initMain() { wl::test::gui::prepareApplication(); }

 private slots:
  void initTestCase() {
    wl::test::gui::isolateSettings();
    mission_ = wl::test::sonarJettyMission("gui_tune_mission");
    wl::ReconstructOptions o;
    o.input = mission_;
    o.out_dir = wl::test::scratchDir("gui_tune_result");
    o.mode = wl::ReconstructMode::Combined;
    o.params.set("trajectory_file", (mission_ / "truth/trajectory.tum").string());
    o.params.set("dt_s", 0.1);
    o.params.set("mesher", "none");
    wl::reconstruct(o, wl::Progress::null());
    result_ = o.out_dir;
    params_ = o.params;
  }

  void disabledWithoutACombinedResultAndSaysWhy() {
    MainWindow w;
    QVERIFY(showExposed(w));
    auto* panel = child<ExtrinsicsPanel>(w, "extrinsicsPanel");
    QVERIFY(!panel->isTuning());
    QVERIFY(!panel->reason().isEmpty());
    QCOMPARE(child<QLabel>(w, "extrinsicsStatus")->text(), panel->reason());
    QVERIFY(!child<QSlider>(w, "extrinsicSlider_x")->isEnabled());
    QVERIFY(!child<QPushButton>(w, "applyExtrinsics")->isEnabled());
  }

  void tuneUndoCompareAndApply() {
    MainWindow w;
    QVERIFY(openCombined(w));
    auto* recon = child<wl::gui::ReconstructPanel>(w, "reconstructPanel");
    auto* params = child<wl::widgets::ParameterPanel>(w, "parameterPanel");
    auto* panel = child<ExtrinsicsPanel>(w, "extrinsicsPanel");
    QVERIFY2(panel->isTuning(), qPrintable(panel->reason()));
    QVERIFY(child<QSlider>(w, "extrinsicSlider_x")->isEnabled());
    auto* layer =
        child<wl::gui::ReconstructionLayers>(w, "reconstructionLayers")->sonarTuningLayer();
    QVERIFY(layer->isVisible());

    // The start: the mission's extrinsics (the parameters leave them unset), not zeros.
    const wl::sonar::Extrinsics e0 = missionExtrinsics(mission_);
    QVERIFY(e0.translation_m.norm() > 0.01);
    QVERIFY((panel->extrinsics().translation_m - e0.translation_m).norm() < 1e-9);
    QVERIFY((panel->extrinsics().rpy_deg - e0.rpy_deg).norm() < 1e-9);
    QCOMPARE(child<QDoubleSpinBox>(w, "extrinsicSpin_x")->value(),
             std::round(e0.translation_m.x() * 1000) / 1000);
    // The parameter panel shows them too for the keys left unset, as unchanged.
    QVERIFY(!params->parameters().isSet("sonar_to_lidar_translation_m"));
    QVERIFY(!params->isModified("sonar_to_lidar_translation_m"));
    QVERIFY(!params->isModified("sonar_to_lidar_rpy_deg"));
    for (const auto& [key, want] : {std::pair{"sonar_to_lidar_translation_m", e0.translation_m},
                                    std::pair{"sonar_to_lidar_rpy_deg", e0.rpy_deg}}) {
      const auto boxes = params->editor(key)->findChildren<QDoubleSpinBox*>();
      QCOMPARE(boxes.size(), 3);
      for (int k = 0; k < 3; ++k)
        QVERIFY2(std::abs(boxes[k]->value() - want[k]) <= std::pow(10.0, -boxes[k]->decimals()),
                 key);
    }

    // The layer is what the core's Reprojector gives, and the score the core's score.
    const wl::CalibrationInputs in = wl::loadCalibrationInputs(result_);
    const wl::sonar::Reprojector rp(in.detections, in.trajectory, in.rule, in.max_gap_s);
    wl::sonar::Reprojector::Frames f0;
    const std::vector<Eigen::Vector3f> p0 = rp.project(e0.pose(), e0.clock_offset_s, &f0);
    bool same_nans = false;
    QVERIFY(maxDistance(*layer, p0, &same_nans) < 1e-5);
    QVERIFY(same_nans);
    const wl::sonar::LidarSurfaceIndex index(in.lidar_map, in.upMap(in.run_extrinsics));
    const wl::sonar::ConsistencyScore core0 =
        index.score(p0, f0.origin, f0.across, in.aperture_deg);
    const auto s0 = panel->score(0);
    QVERIFY(s0);
    QVERIFY2(core0.matched > 100, qPrintable(QString::number(core0.matched)));
    QCOMPARE(s0->matched, core0.matched);
    QCOMPARE(s0->points, core0.points);
    QVERIFY(std::abs(s0->rms_m - core0.rms_m) < 1e-5);
    QVERIFY(s0->median_m > 0 && s0->median_m <= s0->rms_m * 3);
    const QString score_text0 = child<QLabel>(w, "extrinsicsScore")->text();

    // A drag of the x slider by 100 ticks (0.1 m): pressed, moved in steps, released.
    QUndoStack* stack = w.document()->undoStack();
    const int steps_before = stack->count();
    auto* slider = child<QSlider>(w, "extrinsicSlider_x");
    QSignalSpy reprojected(panel, &ExtrinsicsPanel::reprojected);
    slider->setSliderDown(true);
    for (int t = 5; t <= 100; t += 5) {
      slider->setValue(t);
      QTest::qWait(1);
    }
    slider->setSliderDown(false);
    QVERIFY(wl::test::gui::waitForSignal(reprojected, 5000));
    panel->flush();
    QCOMPARE(stack->count(), steps_before + 1);  // one undo step for the whole drag
    QVERIFY(std::abs(panel->extrinsics().translation_m.x() - (e0.translation_m.x() + 0.1)) < 1e-9);
    wl::sonar::Extrinsics e1 = e0;
    e1.translation_m.x() += 0.1;
    const std::vector<Eigen::Vector3f> p1 = rp.project(e1.pose(), e1.clock_offset_s);
    QVERIFY(maxDistance(*layer, p1, &same_nans) < 1e-5);
    QVERIFY(same_nans);
    // Each placed detection moved 0.1 m: the LiDAR's x axis turned into the map frame.
    std::size_t moved = 0;
    for (std::size_t i = 0; i < p0.size(); ++i) {
      if (!p0[i].allFinite()) continue;
      QVERIFY(std::abs((layer->pointAt(i) - p0[i]).norm() - 0.1) < 1e-4);
      ++moved;
    }
    QVERIFY(moved > 1000);
    const auto s1 = panel->score(0);
    QVERIFY(s1 && s1->rms_m != s0->rms_m);
    QVERIFY(child<QLabel>(w, "extrinsicsScore")->text() != score_text0);
    QCOMPARE(child<QDoubleSpinBox>(w, "extrinsicSpin_x")->value(),
             std::round((e0.translation_m.x() + 0.1) * 1000) / 1000);

    // Undo: the values, the slider and the points are back.
    stack->undo();
    panel->flush();
    QVERIFY((panel->extrinsics().translation_m - e0.translation_m).norm() < 1e-12);
    QCOMPARE(slider->value(), 0);
    QVERIFY(maxDistance(*layer, p0, &same_nans) < 1e-5);
    QCOMPARE(panel->score(0)->rms_m, s0->rms_m);
    stack->redo();
    panel->flush();
    QVERIFY(maxDistance(*layer, p1, &same_nans) < 1e-5);

    // A/B: store the dragged set as B, show B, turn its yaw by 2 degrees: each has its score.
    QVERIFY(!child<QPushButton>(w, "toggleExtrinsicsAB")->isEnabled());
    QTest::mouseClick(child<QPushButton>(w, "storeExtrinsicsB"), Qt::LeftButton);
    QVERIFY(child<QPushButton>(w, "toggleExtrinsicsAB")->isEnabled());
    QTest::mouseClick(child<QPushButton>(w, "toggleExtrinsicsAB"), Qt::LeftButton);
    QCOMPARE(panel->state().shown, 1);
    auto* yaw = child<QDoubleSpinBox>(w, "extrinsicSpin_yaw");
    yaw->setValue(e0.rpy_deg.z() + 2.0);
    panel->flush();
    QVERIFY(std::abs(panel->state().sets[1].rpy_deg.z() - (e0.rpy_deg.z() + 2.0)) < 0.006);
    QVERIFY(std::abs(panel->state().sets[0].rpy_deg.z() - e0.rpy_deg.z()) < 1e-12);
    QVERIFY(panel->score(0) && panel->score(1));
    QVERIFY(panel->score(0)->rms_m != panel->score(1)->rms_m);
    QVERIFY(child<QLabel>(w, "extrinsicsAB")->text().contains(QStringLiteral("<b>B")));
    QTest::mouseClick(child<QPushButton>(w, "toggleExtrinsicsAB"), Qt::LeftButton);
    panel->flush();
    QCOMPARE(panel->state().shown, 0);
    QVERIFY(maxDistance(*layer, p1, &same_nans) < 1e-5);  // A is the dragged set again

    // Apply A: the parameters, the history ("hand"), the sonar stage stale; undo takes them back.
    auto* status = recon->stageStatus();
    QVERIFY(status->state("sonar") != wl::gui::StageState::Stale);
    const std::size_t history = w.document()->project().extrinsics_history.size();
    const int before_apply = stack->count();
    QTest::mouseClick(child<QPushButton>(w, "applyExtrinsics"), Qt::LeftButton);
    QCOMPARE(stack->count(), before_apply + 1);
    // What a run uses: the values set, or the mission's where Apply left one as it was.
    const auto shown3 = [&](const char* key) {
      const nlohmann::json& v = params->shownValue(key);
      return Eigen::Vector3d(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
    };
    QVERIFY((shown3("sonar_to_lidar_translation_m") - e1.translation_m).norm() < 1e-9);
    QVERIFY((shown3("sonar_to_lidar_rpy_deg") - e1.rpy_deg).norm() < 1e-9);
    QCOMPARE(params->shownValue("sonar_clock_offset_s").get<double>(), e1.clock_offset_s);
    const auto& h = w.document()->project().extrinsics_history;
    QCOMPARE(h.size(), history + 1);
    QCOMPARE(h.back().how, std::string("hand"));
    QVERIFY((h.back().translation_m - e1.translation_m).norm() < 1e-9);
    QCOMPARE(status->state("sonar"), wl::gui::StageState::Stale);
    const auto because = status->staleBecause("sonar");
    QVERIFY(std::find(because.begin(), because.end(), "sonar_to_lidar_translation_m") !=
            because.end());
    stack->undo();
    QCOMPARE(w.document()->project().extrinsics_history.size(), history);
    QVERIFY(!params->parameters().isSet("sonar_to_lidar_translation_m"));
    QVERIFY(status->state("sonar") != wl::gui::StageState::Stale);
  }

  // Refine automatically: in the background (progress shown, Cancel enabled), Cancel stops
  // it; a full run gives a value and a sigma or "not constrained" per parameter, and Apply
  // refined moves the sliders there and records a "refined" history entry.
  void refineCancelAndApplyRefined() {
    MainWindow w;
    QVERIFY(openCombined(w));
    auto* panel = child<ExtrinsicsPanel>(w, "extrinsicsPanel");
    QVERIFY2(panel->isTuning(), qPrintable(panel->reason()));
    auto* job = panel->refineJob();
    QVERIFY(!child<QPushButton>(w, "applyRefined")->isEnabled());  // nothing refined yet

    QSignalSpy cancelled(job, &wl::gui::RefineJob::cancelled);
    QTest::mouseClick(child<QPushButton>(w, "refineExtrinsics"), Qt::LeftButton);
    QVERIFY(job->isRunning());
    QVERIFY(child<QProgressBar>(w, "refineProgress")->isVisible());
    QVERIFY(child<QPushButton>(w, "cancelRefine")->isEnabled());
    QVERIFY(!child<QPushButton>(w, "refineExtrinsics")->isEnabled());
    QTest::qWait(300);
    QElapsedTimer t;
    t.start();
    QTest::mouseClick(child<QPushButton>(w, "cancelRefine"), Qt::LeftButton);
    QVERIFY(wl::test::gui::waitForSignal(cancelled, 20000));
    qInfo("refinement cancelled after %lld ms", static_cast<long long>(t.elapsed()));
    QVERIFY(!job->isRunning());
    QVERIFY(!panel->refined());

    // Start 5 cm off in y: the fit moves y back towards the mission's value.
    const wl::sonar::Extrinsics e0 = panel->extrinsics();
    panel->setValue(1, e0.translation_m.y() + 0.05);
    QSignalSpy finished(job, &wl::gui::RefineJob::finished);
    QVERIFY(panel->refine());
    QVERIFY(wl::test::gui::waitForSignal(finished, 240000));
    QVERIFY(panel->refined());
    const wl::sonar::CalibrationResult& r = *panel->refined();
    const QString text = child<QLabel>(w, "refineResult")->text();
    for (int k = 0; k < wl::sonar::kCalibrationDofs; ++k)
      if (!r.observable[static_cast<std::size_t>(k)])
        QVERIFY2(r.value.vector()(k) == r.start.vector()(k), wl::sonar::kCalibrationNames[k]);
    QVERIFY2(text.contains(QStringLiteral("±")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("not constrained")), qPrintable(text));
    QVERIFY(child<QPushButton>(w, "applyRefined")->isEnabled());

    QUndoStack* stack = w.document()->undoStack();
    const std::size_t history = w.document()->project().extrinsics_history.size();
    const int steps = stack->count();
    QTest::mouseClick(child<QPushButton>(w, "applyRefined"), Qt::LeftButton);
    panel->flush();
    QCOMPARE(stack->count(), steps + 1);
    QVERIFY((panel->extrinsics().translation_m - r.value.translation_m).norm() < 1e-12);
    const auto& h = w.document()->project().extrinsics_history;
    QCOMPARE(h.size(), history + 1);
    QCOMPARE(h.back().how, std::string("refined"));
    QVERIFY((h.back().translation_m - r.value.translation_m).norm() < 1e-9);
    const auto* params = child<wl::widgets::ParameterPanel>(w, "parameterPanel");
    const nlohmann::json& tv = params->shownValue("sonar_to_lidar_translation_m");
    QVERIFY((Eigen::Vector3d(tv[0].get<double>(), tv[1].get<double>(), tv[2].get<double>()) -
             r.value.translation_m)
                .norm() < 1e-9);
    stack->undo();
    panel->flush();
    QCOMPARE(w.document()->project().extrinsics_history.size(), history);
    QVERIFY(std::abs(panel->extrinsics().translation_m.y() - (e0.translation_m.y() + 0.05)) <
            1e-12);
  }

 private:
  // w shown with the mission open, Reconstruct aimed at the combined result (same mode,
  // folder and parameters) and the result opened.
  [[nodiscard]] bool openCombined(MainWindow& w) {
    if (!showExposed(w, QSize(1200, 900)) || !w.openInput(mission_)) return false;
    auto* recon = child<wl::gui::ReconstructPanel>(w, "reconstructPanel");
    recon->setMode(wl::ReconstructMode::Combined);
    recon->setOutputDir(result_);
    child<wl::widgets::ParameterPanel>(w, "parameterPanel")->setParameters(params_);
    QString error;
    if (!w.openResult(result_, &error)) qWarning("%s", qPrintable(error));
    return error.isEmpty();
  }

  fs::path mission_, result_;
  wl::ParameterSet params_;
};

QTEST_MAIN(TestExtrinsicsPanel)
#include "test_extrinsics_panel.moc"
