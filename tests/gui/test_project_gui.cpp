// Project files in the window (app/gui/project_session, docs/cli.md "waterline"), driven
// through the real actions and widgets: a parameter and view settings changed, Save As
// through the file dialog, the window closed and a new one opened from File > Open
// Recent finds all of it (and the camera) as it was; the title names the file and shows
// the modified state; closing or opening with unsaved changes asks (Cancel keeps the
// window, Save saves); an autosave left by a session that did not exit (its marker left
// behind) is offered and restored; a finished reconstruction autosaves; damaged,
// unknown-version and version-0 files; and
// `waterline PROJECT.wlproj --screenshot` through the binary.
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTimer>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>

#include "app/gui/main_window.hpp"
#include "app/gui/project_document.hpp"
#include "app/gui/project_session.hpp"
#include "app/gui/project_view.hpp"
#include "app/gui/reconstruct_panel.hpp"
#include "app/gui/session_lock.hpp"
#include "core/project/project_file.hpp"
#include "tests/common/test_support.hpp"
#include "tests/gui/gui_fixture.hpp"
#include "widgets/parameter_panel.hpp"

using wl::gui::MainWindow;
using wl::test::gui::child;
using wl::test::gui::showExposed;
using wl::test::gui::whenModal;
namespace fs = std::filesystem;

namespace {

fs::path g_mission;

QString q(const fs::path& p) { return QString::fromStdString(p.string()); }

void clickButton(QMessageBox::StandardButton which, const char* box_name) {
  whenModal<QMessageBox>([which, box_name](QMessageBox* box) {
    QCOMPARE(box->objectName(), QString::fromLatin1(box_name));
    box->button(which)->click();
  });
}

void saveAsThroughTheDialog(MainWindow& w, const fs::path& file) {
  whenModal<QFileDialog>([file](QFileDialog* d) {
    d->selectFile(q(file));
    static_cast<QDialog*>(d)->accept();  // QFileDialog::accept, public through QDialog
  });
  child<QAction>(w, "saveProjectAsAction")->trigger();
}

double pointSize(const MainWindow& w) { return child<QDoubleSpinBox>(w, "pointSize")->value(); }

bool sameCamera(const wl::CameraState& a, const wl::CameraState& b) {
  for (int i = 0; i < 3; ++i)
    if (std::abs(a.position[i] - b.position[i]) > 1e-9 ||
        std::abs(a.focal_point[i] - b.focal_point[i]) > 1e-9 ||
        std::abs(a.view_up[i] - b.view_up[i]) > 1e-9)
      return false;
  return std::abs(a.view_angle_deg - b.view_angle_deg) < 1e-9;
}

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

}  // namespace

class TestProjectGui : public QObject {
  Q_OBJECT
 public:
  static void initMain() { wl::test::gui::prepareApplication(); }

 private slots:
  void initTestCase() {
    wl::test::gui::isolateSettings();
    QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
    QSettings().remove(QStringLiteral("project/recent"));
    QSettings().remove(QStringLiteral("autosave/intervalMinutes"));
    std::error_code ec;
    fs::remove_all(wl::gui::SessionLock::folder(), ec);
    g_mission = wl::test::gui::tinyJettyMission("project_gui_mission", 4, 500);
  }

  void saveCloseReopenFindsEverything() {
    const fs::path file = wl::test::scratchDir("project_gui_save") / "survey.wlproj";
    auto w = std::make_unique<MainWindow>();
    QVERIFY(showExposed(*w));
    QString error;
    QVERIFY2(w->openInput(g_mission, &error), qPrintable(error));
    QVERIFY2(w->windowTitle().contains("jetty3 (unsaved project)"), qPrintable(w->windowTitle()));
    QVERIFY(!w->isWindowModified());

    child<QDoubleSpinBox>(*w, "cell_size_m")->setValue(0.3);  // a parameter
    QVERIFY(w->isWindowModified());
    child<QDoubleSpinBox>(*w, "pointSize")->setValue(4.5);  // view settings
    auto* maps = child<QComboBox>(*w, "colourMap");
    maps->setFocus();
    QTest::keyClick(maps, Qt::Key_Down);
    QCOMPARE(maps->currentIndex(), 1);
    QTest::mouseClick(child<QCheckBox>(*w, "accumulate"), Qt::LeftButton);
    QVERIFY(child<QCheckBox>(*w, "accumulate")->isChecked());
    child<QSpinBox>(*w, "scanSpin")->setValue(6);
    w->viewport()->setViewPreset(wl::widgets::ViewPreset::Top);
    const wl::CameraState camera = wl::gui::cameraOf(*w->viewport());

    saveAsThroughTheDialog(*w, file);
    QVERIFY(fs::exists(file));
    QVERIFY2(w->windowTitle().contains("survey.wlproj"), qPrintable(w->windowTitle()));
    QVERIFY(!w->isWindowModified());
    QVERIFY(w->close());  // clean: no question
    w.reset();

    auto w2 = std::make_unique<MainWindow>();
    QVERIFY(showExposed(*w2));
    auto* recent = child<QAction>(*w2, "recentProject1");
    QCOMPARE(recent->data().toString(), q(file));
    recent->trigger();
    QVERIFY2(w2->windowTitle().contains("survey.wlproj"), qPrintable(w2->windowTitle()));
    QVERIFY(!w2->isWindowModified());
    QCOMPARE(child<QDoubleSpinBox>(*w2, "cell_size_m")->value(), 0.3);
    QCOMPARE(child<wl::widgets::ParameterPanel>(*w2, "parameterPanel")
                 ->parameters()
                 .getDouble("cell_size_m"),
             0.3);
    QCOMPARE(pointSize(*w2), 4.5);
    QCOMPARE(child<QComboBox>(*w2, "colourMap")->currentIndex(), 1);
    QVERIFY(child<QCheckBox>(*w2, "accumulate")->isChecked());
    QCOMPARE(child<QSpinBox>(*w2, "scanSpin")->value(), 6);
    QVERIFY(sameCamera(wl::gui::cameraOf(*w2->viewport()), camera));
    QCOMPARE(w2->reconstructPanel()->outputDir(),
             wl::readProjectFile(file).result_dir);  // the result folder too
    QVERIFY(w2->close());
  }

  void unsavedChangesAsk() {
    const fs::path dir = wl::test::scratchDir("project_gui_unsaved");
    MainWindow w;
    QVERIFY(showExposed(w));
    QVERIFY(w.openInput(g_mission));
    QVERIFY(w.session()->saveTo(dir / "a.wlproj"));
    QVERIFY(w.session()->saveTo(dir / "b.wlproj"));  // b is now the project, a the recent one
    child<QDoubleSpinBox>(w, "pointSize")->setValue(6.5);
    QVERIFY(w.isWindowModified());

    clickButton(QMessageBox::Cancel, "unsavedChangesBox");  // closing: Cancel keeps it
    QVERIFY(!w.close());
    QVERIFY(w.isVisible());
    QCOMPARE(pointSize(w), 6.5);

    clickButton(QMessageBox::Cancel, "unsavedChangesBox");  // opening another: Cancel too
    child<QAction>(w, "recentProject2")->trigger();
    QVERIFY(w.windowTitle().contains("b.wlproj"));
    QCOMPARE(pointSize(w), 6.5);

    clickButton(QMessageBox::Save, "unsavedChangesBox");  // closing: Save saves, then closes
    QVERIFY(w.close());
    QCOMPARE(wl::readProjectFile(dir / "b.wlproj").views.front().point_size_px, 6.5);
    QCOMPARE(wl::readProjectFile(dir / "a.wlproj").views.front().point_size_px, 2.0);
  }

  void autosaveOfferedAfterACrash() {
    const fs::path file = wl::test::scratchDir("project_gui_crash") / "p.wlproj";
    const fs::path autosave = file.string() + ".autosave";
    QSettings().setValue(QStringLiteral("autosave/intervalMinutes"), 0.002);  // 120 ms
    {
      auto* crashed = new MainWindow;
      QVERIFY(showExposed(*crashed));
      QVERIFY(crashed->openInput(g_mission));
      QVERIFY(crashed->session()->saveTo(file));
      QVERIFY(!fs::exists(autosave));  // nothing unsaved, nothing to autosave
      child<QDoubleSpinBox>(*crashed, "cell_size_m")->setValue(0.42);
      child<QDoubleSpinBox>(*crashed, "pointSize")->setValue(7.0);
      QTRY_VERIFY_WITH_TIMEOUT(fs::exists(autosave), 5000);
      QTest::qWait(300);  // one more autosave after the last edit
      // The crash: the window goes without closing, its session marker stays behind.
      delete crashed;
    }
    QSettings().remove(QStringLiteral("autosave/intervalMinutes"));
    QCOMPARE(wl::gui::SessionLock::stale().size(), std::size_t(1));
    QCOMPARE(wl::readProjectFile(file).parameters.getDouble("cell_size_m"), 0.18);  // unsaved

    MainWindow w;
    QVERIFY(showExposed(w));
    whenModal<QMessageBox>([](QMessageBox* box) {
      QCOMPARE(box->objectName(), QStringLiteral("recoverAutosaveBox"));
      child<QPushButton>(*box, "restoreButton")->click();
    });
    QVERIFY(w.session()->offerRecovery());
    QCOMPARE(child<QDoubleSpinBox>(w, "cell_size_m")->value(), 0.42);
    QCOMPARE(pointSize(w), 7.0);
    QVERIFY2(w.windowTitle().contains("p.wlproj"), qPrintable(w.windowTitle()));
    QVERIFY(w.isWindowModified());  // restored, not saved
    QVERIFY(wl::gui::SessionLock::stale().empty());

    child<QAction>(w, "saveProjectAction")->trigger();
    QVERIFY(!w.isWindowModified());
    QVERIFY(!fs::exists(autosave));  // a clean save removes it
    QCOMPARE(wl::readProjectFile(file).parameters.getDouble("cell_size_m"), 0.42);
    QVERIFY(w.close());
    QVERIFY(!fs::exists(w.session()->autosaveFile()));
    // A clean exit leaves no marker: nothing is offered next time.
    QVERIFY(wl::gui::SessionLock::stale().empty());
    MainWindow next;
    QVERIFY(!next.session()->offerRecovery());
    QVERIFY(next.close());
  }

  void autosaveAfterAFinishedReconstruction() {
    MainWindow w;
    QVERIFY(showExposed(w));
    QVERIFY(w.openInput(g_mission));  // untitled: all of it would be lost in a crash
    const fs::path autosave = w.session()->autosaveFile();
    std::error_code ec;
    fs::remove(autosave, ec);
    w.reconstructPanel()->setMode(wl::ReconstructMode::Online);  // the quick stages
    const fs::path out = wl::test::scratchDir("project_gui_job");
    w.reconstructPanel()->setOutputDir(out);
    QSignalSpy ended(&w, &MainWindow::reconstructionEnded);
    QVERIFY(w.startReconstruction());
    QVERIFY(wl::test::gui::waitForSignal(ended, 120000));
    QVERIFY2(ended.first().first().toBool(), qPrintable(w.lastReconstructError()));
    QVERIFY(fs::exists(autosave));
    const wl::Project saved = wl::readProjectFile(autosave);
    QVERIFY(saved.mode == wl::ReconstructMode::Online);
    QCOMPARE(saved.result_dir, out);
    QVERIFY(w.close());
    QVERIFY(!fs::exists(autosave));  // a clean exit removes it
  }

  void damagedUnknownAndVersionZeroFiles() {
    const fs::path dir = wl::test::scratchDir("project_gui_files");
    MainWindow w;
    QVERIFY(showExposed(w));
    QString error;
    writeText(dir / "damaged.wlproj", "{\"format\": \"waterline-project\", \"version\": 1, \"inp");
    QVERIFY(!w.session()->openProject(dir / "damaged.wlproj", &error));
    QVERIFY2(error.contains(q(dir / "damaged.wlproj")) && error.contains("not valid JSON"),
             qPrintable(error));
    QVERIFY(!w.document()->hasInput());  // nothing half-opened
    writeText(dir / "future.wlproj", R"({"format": "waterline-project", "version": 5})");
    QVERIFY(!w.session()->openProject(dir / "future.wlproj", &error));
    QVERIFY2(error.contains("future.wlproj") && error.contains("version 5"), qPrintable(error));

    writeText(dir / "old.wlproj", R"({"format": "waterline-project", "version": 0, "input": ")" +
                                      g_mission.string() +
                                      R"(", "parameters": {"cell_size_m": 0.25}})");
    QVERIFY2(w.session()->openProject(dir / "old.wlproj", &error), qPrintable(error));
    QCOMPARE(child<QDoubleSpinBox>(w, "cell_size_m")->value(), 0.25);
    QVERIFY(w.windowTitle().contains("old.wlproj"));
    QVERIFY(w.isWindowModified());  // migrated: saving writes version 1
    QVERIFY(w.session()->save());
    QVERIFY(!w.isWindowModified());
    QCOMPARE(wl::readProjectFile(dir / "old.wlproj").file_version, 1);
    QVERIFY(w.close());
  }

  void binaryOpensAProject() {
    const fs::path dir = wl::test::scratchDir("project_gui_binary");
    {
      MainWindow w;
      QVERIFY(w.openInput(g_mission));
      QVERIFY(w.session()->saveTo(dir / "p.wlproj"));
      QVERIFY(w.close());
    }
    writeText(dir / "bad.wlproj", "{");
    for (const auto& [name, code] : {std::pair{"p.wlproj", 0}, std::pair{"bad.wlproj", 3}}) {
      QProcess proc;
      proc.start(QStringLiteral(WATERLINE_BINARY_DIR "/bin/waterline"),
                 QStringList{q(dir / name), "--screenshot", q(dir / "shot.png"), "--window-size",
                             "640x480"});
      QVERIFY(proc.waitForFinished(60000));
      QCOMPARE(proc.exitStatus(), QProcess::NormalExit);
      QVERIFY2(proc.exitCode() == code, proc.readAllStandardError().constData());
    }
    QVERIFY(fs::file_size(dir / "shot.png") > 1000);
  }
};

QTEST_MAIN(TestProjectGui)
#include "test_project_gui.moc"
