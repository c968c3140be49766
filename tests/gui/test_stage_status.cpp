// The stage status of the Reconstruct dock's parameter panel, driven through the real
// window under Xvfb on a tiny simulated mission: before the first run every stage reads
// "Not run yet"; after a reconstruction all are up to date; a new occupancy threshold
// makes the occupancy-export and mesh sections stale (naming the edit) and leaves the
// others up to date; Reconstruct then re-runs only those two (the job's stage records
// say which ran); resetting the threshold and undoing the reset move the states with
// the value; with Auto-update on, a threshold edit reconstructs by itself, a cell-size
// edit does not.
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>

#include "app/gui/main_window.hpp"
#include "app/gui/project_document.hpp"
#include "app/gui/reconstruct_panel.hpp"
#include "app/gui/reconstruction_layers.hpp"
#include "app/gui/stage_status.hpp"
#include "core/pipeline/parameter_table.hpp"
#include "tests/common/test_support.hpp"
#include "tests/gui/gui_fixture.hpp"
#include "widgets/parameter_panel.hpp"

using wl::gui::MainWindow;
using wl::gui::StageState;
using wl::test::gui::child;
using wl::test::gui::showExposed;

namespace {

// The stages of an offline run with a mesh, in order.
const std::vector<std::string> kOffline = {"registration", "refinement",       "dense",
                                           "occupancy",    "occupancy_export", "mesh"};

QString statusText(const MainWindow& w, const std::string& stage) {
  return child<QLabel>(w, ("stageStatus_" + stage).c_str())->text();
}

bool waitForEnd(QSignalSpy& ended, int timeout_ms) {
  return wl::test::gui::waitForSignal(ended, timeout_ms) && ended.last().first().toBool();
}

const wl::StageRecord* recordOf(const wl::gui::ReconstructionResult& r, const std::string& name) {
  for (const auto& s : r.stages)
    if (s.name == name) return &s;
  return nullptr;
}

// Shows w with the mission open, results going to a fresh scratch folder, every scan
// used and a shallow Poisson mesh (a quick run).
[[nodiscard]] bool openTiny(MainWindow& w, const std::filesystem::path& mission,
                            const char* scratch) {
  if (!showExposed(w, QSize(1100, 900)) || !w.openInput(mission)) return false;
  child<wl::gui::ReconstructPanel>(w, "reconstructPanel")
      ->setOutputDir(wl::test::scratchDir(scratch));
  auto* params = child<wl::widgets::ParameterPanel>(w, "parameterPanel");
  return params->edit("dt_s", 0.1) && params->edit("poisson_depth", 7);
}

}  // namespace

class TestStageStatus : public QObject {
  Q_OBJECT
 public:
  static void initMain() { wl::test::gui::prepareApplication(); }

 private slots:
  void initTestCase() {
    wl::test::gui::isolateSettings();
    QSettings().remove(QStringLiteral("reconstruct/autoUpdate"));  // a previous run's choice
    mission_ = wl::test::gui::tinyJettyMission("gui_stage_mission", 5, 2000);
  }

  void aThresholdEditMakesOnlyTheExportAndTheMeshStale() {
    MainWindow w;
    QVERIFY(openTiny(w, mission_, "gui_stage_out"));
    auto* params = child<wl::widgets::ParameterPanel>(w, "parameterPanel");
    auto* status = child<wl::gui::StageStatus>(w, "stageStatus");
    for (const auto& s : kOffline) {
      QCOMPARE(status->state(s), StageState::NotRun);
      QCOMPARE(statusText(w, s), QStringLiteral("Not run yet"));
    }
    QCOMPARE(status->state("sonar"), StageState::NotInMode);  // offline: no sonar stage

    // Reconstruct; while it runs, a section says so.
    QSignalSpy ended(&w, &MainWindow::reconstructionEnded);
    bool saw_running = false;
    QTest::mouseClick(child<QPushButton>(w, "reconstructButton"), Qt::LeftButton);
    QElapsedTimer t;
    t.start();
    while (ended.isEmpty() && t.elapsed() < 120000) {
      for (const auto& s : kOffline)
        if (statusText(w, s).startsWith(QStringLiteral("Running"))) saw_running = true;
      QTest::qWait(10);
    }
    QVERIFY2(waitForEnd(ended, 1000), qPrintable(w.lastReconstructError()));
    QVERIFY(saw_running);
    for (const auto& s : kOffline) {
      QCOMPARE(status->state(s), StageState::UpToDate);
      QCOMPARE(statusText(w, s), QStringLiteral("Up to date"));
    }

    // A new threshold, typed into its editor: only the export and the mesh are stale.
    auto* threshold = qobject_cast<QDoubleSpinBox*>(params->editor("occupancy_threshold"));
    QVERIFY(threshold);
    threshold->setValue(0.6);
    for (const auto& s : kOffline) {
      const bool stale = s == "occupancy_export" || s == "mesh";
      QCOMPARE(status->state(s), stale ? StageState::Stale : StageState::UpToDate);
      if (stale) {
        QCOMPARE(status->staleBecause(s), std::vector<std::string>{"occupancy_threshold"});
        QCOMPARE(statusText(w, s), QStringLiteral("Stale: Occupancy threshold changed"));
      } else {
        QCOMPARE(statusText(w, s), QStringLiteral("Up to date"));
      }
    }
    QCOMPARE(status->staleStages(), (std::vector<std::string>{"occupancy_export", "mesh"}));

    // Reconstruct re-runs only those: the job's records say which stages ran.
    ended.clear();
    QTest::mouseClick(child<QPushButton>(w, "reconstructButton"), Qt::LeftButton);
    QVERIFY2(waitForEnd(ended, 120000), qPrintable(w.lastReconstructError()));
    const auto r = child<wl::gui::ReconstructionLayers>(w, "reconstructionLayers")->result();
    QVERIFY(r);
    for (const auto& s : kOffline) {
      const wl::StageRecord* rec = recordOf(*r, s);
      QVERIFY2(rec, s.c_str());
      const bool reran = s == "occupancy_export" || s == "mesh";
      QVERIFY2(rec->cached == !reran, s.c_str());
      QCOMPARE(r->report["stages"][s]["cached"].get<bool>(), !reran);
      QCOMPARE(status->state(s), StageState::UpToDate);
    }
    QCOMPARE(r->report["parameters"]["occupancy_threshold"].get<double>(), 0.6);

    // Reset: the 0.5 results are in the cache (not the ones shown); undo brings 0.6 back.
    QUndoStack* stack = child<wl::gui::ProjectDocument>(w, "projectDocument")->undoStack();
    const int steps = stack->count();
    auto* reset = child<QToolButton>(w, "reset_occupancy_threshold");
    QVERIFY(reset->isVisible());
    reset->click();
    QCOMPARE(stack->count(), steps + 1);
    QCOMPARE(params->parameters().getDouble("occupancy_threshold"), 0.5);
    QCOMPARE(threshold->value(), 0.5);
    QCOMPARE(status->state("occupancy_export"), StageState::Cached);
    QCOMPARE(status->state("mesh"), StageState::Cached);
    QCOMPARE(status->state("occupancy"), StageState::UpToDate);
    QVERIFY(statusText(w, "mesh").contains(QStringLiteral("Occupancy threshold")));
    stack->undo();
    QCOMPARE(params->parameters().getDouble("occupancy_threshold"), 0.6);
    QCOMPARE(threshold->value(), 0.6);
    QCOMPARE(status->state("occupancy_export"), StageState::UpToDate);
    QCOMPARE(status->state("mesh"), StageState::UpToDate);
  }

  void autoUpdateRerunsTheCheapStagesByItself() {
    MainWindow w;
    QVERIFY(openTiny(w, mission_, "gui_stage_auto"));
    auto* params = child<wl::widgets::ParameterPanel>(w, "parameterPanel");
    auto* status = child<wl::gui::StageStatus>(w, "stageStatus");
    auto* autoUpdate = child<QCheckBox>(w, "autoUpdate");
    QVERIFY(!autoUpdate->isChecked());
    // Auto-update does not run the whole pipeline: a first run needs Reconstruct.
    autoUpdate->setChecked(true);
    params->edit("poisson_depth", 6);
    QTest::qWait(800);
    QVERIFY(!w.isReconstructing());
    QSignalSpy ended(&w, &MainWindow::reconstructionEnded);
    QTest::mouseClick(child<QPushButton>(w, "reconstructButton"), Qt::LeftButton);
    QVERIFY2(waitForEnd(ended, 120000), qPrintable(w.lastReconstructError()));

    // A threshold edit: the run starts by itself and re-runs the export and the mesh only.
    ended.clear();
    qobject_cast<QDoubleSpinBox*>(params->editor("occupancy_threshold"))->setValue(0.65);
    QVERIFY2(waitForEnd(ended, 120000), qPrintable(w.lastReconstructError()));
    const auto r = child<wl::gui::ReconstructionLayers>(w, "reconstructionLayers")->result();
    QVERIFY(r);
    QCOMPARE(r->report["parameters"]["occupancy_threshold"].get<double>(), 0.65);
    for (const auto& s : kOffline) {
      const wl::StageRecord* rec = recordOf(*r, s);
      QVERIFY2(rec && rec->cached == !(s == "occupancy_export" || s == "mesh"), s.c_str());
    }
    for (const auto& s : kOffline) QCOMPARE(status->state(s), StageState::UpToDate);

    // A cell-size edit makes ICP stale: no run by itself, the status line says why.
    ended.clear();
    qobject_cast<QDoubleSpinBox*>(params->editor("cell_size_m"))->setValue(0.25);
    QCOMPARE(status->state("registration"), StageState::Stale);
    QTest::qWait(800);
    QVERIFY(ended.isEmpty());
    QVERIFY(!w.isReconstructing());
    QVERIFY(child<QLabel>(w, "reconstructStatus")->text().contains(QStringLiteral("Registration")));
  }

 private:
  std::filesystem::path mission_;
};

QTEST_MAIN(TestStageStatus)
#include "test_stage_status.moc"
