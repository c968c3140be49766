// File > Export (docs/user-guide.md "Exporting"): each output of a result exported
// through the real menu entry and QFileDialog (answered by the test) on the background
// job, and the file compared with what `waterline-cli export` writes for the same result:
// byte for byte (the side file parsed, apart from who wrote it); the format from the
// extension or, without one, from the dialog's filter; an entry disabled with its reason
// when the result lacks its output; a cancelled export ends within a second and leaves no
// file; a failed one shows its reason in a message box naming the file. Screenshot of the
// View saves the 3-D view at the size asked for, with the model in it, and leaves the
// view its size.
#include <vtkRenderer.h>

#include <QAction>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QMessageBox>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QToolButton>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/gui/main_window.hpp"
#include "app/gui/result_export_menu.hpp"
#include "app/gui/screenshot.hpp"
#include "app/gui/view_screenshot.hpp"
#include "core/io/ply.hpp"
#include "tests/common/cli_runner.hpp"
#include "tests/common/test_support.hpp"
#include "tests/gui/gui_fixture.hpp"
#include "widgets/viewport.hpp"

using wl::gui::MainWindow;
using wl::gui::ResultExportMenu;
using wl::test::gui::child;
namespace fs = std::filesystem;

namespace {

// Answers the next QFileDialog with file, choosing the name filter that contains filter.
void answerFileDialog(const fs::path& file, const QString& filter) {
  wl::test::gui::whenModal<QFileDialog>([file, filter](QFileDialog* d) {
    for (const QString& f : d->nameFilters())
      if (f.contains(filter)) d->selectNameFilter(f);
    d->selectFile(QString::fromStdString(file.string()));
    static_cast<QDialog*>(d)->accept();  // QFileDialog::accept, public through QDialog
  });
}

std::string bytes(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json sideFile(const fs::path& f) {
  nlohmann::json j = nlohmann::json::parse(bytes(f.string() + ".frame.json"));
  j.erase("written_by");
  j.erase("file");
  return j;
}

QString q(const fs::path& p) { return QString::fromStdString(p.string()); }

}  // namespace

class TestGuiExport : public QObject {
  Q_OBJECT
 public:
  static void initMain() { wl::test::gui::prepareApplication(); }

 private slots:
  void initTestCase() {
    wl::test::gui::isolateSettings();
    QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
    const fs::path mission = wl::test::gui::tinyJettyMission("gui_export_mission", 7, 2000);
    out_ = wl::test::gui::reconstructForTest(mission, "gui_export_result", 0.5, 7);
    for (const char* f : {"mesh.ply", "dense.ply", "map.ply", "occupancy.bt", "trajectory.tum"})
      QVERIFY2(fs::exists(out_ / f), f);
  }

  void exportEachKindAsTheCliDoes_data() {
    QTest::addColumn<QString>("action");
    QTest::addColumn<QString>("filter");
    QTest::addColumn<QString>("name");  // as typed in the dialog
    QTest::addColumn<QString>("what");
    QTest::addColumn<QString>("file");  // as written
    QTest::newRow("mesh ply") << "exportMeshAction"
                              << "PLY"
                              << "m.ply"
                              << "mesh"
                              << "m.ply";
    QTest::newRow("mesh obj") << "exportMeshAction"
                              << "PLY"
                              << "m.obj"
                              << "mesh"
                              << "m.obj";
    QTest::newRow("mesh stl, from the filter") << "exportMeshAction"
                                               << "STL"
                                               << "m"
                                               << "mesh"
                                               << "m.stl";
    QTest::newRow("dense ply") << "exportCloudAction"
                               << "Dense cloud, PLY"
                               << "d.ply"
                               << "dense"
                               << "d.ply";
    QTest::newRow("dense las") << "exportCloudAction"
                               << "Dense cloud, LAS"
                               << "d.las"
                               << "dense"
                               << "d.las";
    QTest::newRow("map pcd, from the filter") << "exportCloudAction"
                                              << "Map cloud, PCD"
                                              << "c"
                                              << "map"
                                              << "c.pcd";
    QTest::newRow("occupancy bt") << "exportOccupancyAction"
                                  << "OctoMap"
                                  << "o"
                                  << "occupancy"
                                  << "o.bt";
    QTest::newRow("trajectory tum") << "exportTrajectoryAction"
                                    << "TUM"
                                    << "t.tum"
                                    << "trajectory"
                                    << "t.tum";
    QTest::newRow("trajectory csv, from the filter") << "exportTrajectoryAction"
                                                     << "CSV"
                                                     << "t"
                                                     << "trajectory"
                                                     << "t.csv";
  }

  void exportEachKindAsTheCliDoes() {
    QFETCH(QString, action);
    QFETCH(QString, filter);
    QFETCH(QString, name);
    QFETCH(QString, what);
    QFETCH(QString, file);
    MainWindow w;
    QVERIFY(wl::test::gui::showExposed(w));
    auto* a = child<QAction>(w, action.toLatin1().constData());
    QVERIFY(!a->isEnabled());  // nothing shown yet
    QString error;
    QVERIFY2(w.openResult(out_, &error), qPrintable(error));
    QVERIFY2(a->isEnabled(), qPrintable(a->toolTip()));
    auto* exports = child<ResultExportMenu>(w, "resultExport");
    QSignalSpy ended(exports, &ResultExportMenu::exportEnded);

    const fs::path dir = wl::test::scratchDir("gui_export_out");
    answerFileDialog(dir / name.toStdString(), filter);
    a->trigger();
    QVERIFY(wl::test::gui::waitForSignal(ended, 60000));
    QVERIFY2(ended.first().first().toBool(), qPrintable(exports->lastError()));
    const fs::path got = dir / file.toStdString();
    QVERIFY2(fs::exists(got), got.c_str());
    QVERIFY2(w.statusBar()->currentMessage().contains(file),
             qPrintable(w.statusBar()->currentMessage()));

    const fs::path ref = wl::test::scratchDir("gui_export_cli") / file.toStdString();
    const auto run = wl::test::runCli({"export", q(out_), "--what", what, "--out", q(ref)}, 60000);
    QVERIFY2(run.code == 0, qPrintable(run.err));
    QVERIFY(bytes(got) == bytes(ref));
    QCOMPARE(sideFile(got), sideFile(ref));
    if (file.endsWith(QStringLiteral(".obj")))
      QVERIFY(bytes(dir / "m.mtl") == bytes(ref.parent_path() / "m.mtl"));
  }

  void entriesWithoutTheirOutputAreDisabled() {
    const fs::path partial = wl::test::scratchDir("gui_export_partial");
    for (const char* f : {"dense.ply", "map.ply", "trajectory.tum", "report.json"})
      fs::copy_file(out_ / f, partial / f);
    MainWindow w;
    QVERIFY(wl::test::gui::showExposed(w));
    QString error;
    QVERIFY2(w.openResult(partial, &error), qPrintable(error));
    auto* mesh = child<QAction>(w, "exportMeshAction");
    auto* occupancy = child<QAction>(w, "exportOccupancyAction");
    QVERIFY(!mesh->isEnabled());
    QVERIFY2(mesh->toolTip().contains(QStringLiteral("no mesh")), qPrintable(mesh->toolTip()));
    QVERIFY(!occupancy->isEnabled());
    QVERIFY2(occupancy->toolTip().contains(QStringLiteral("no occupancy grid")),
             qPrintable(occupancy->toolTip()));
    QVERIFY(child<QAction>(w, "exportCloudAction")->isEnabled());
    QVERIFY(child<QAction>(w, "exportTrajectoryAction")->isEnabled());
  }

  void cancelledExportLeavesNoFile() {
    // A dense cloud big enough that reading it outlasts the click on Cancel.
    const fs::path big = wl::test::scratchDir("gui_export_big");
    wl::PointCloud c;
    for (int i = 0; i < 3'000'000; ++i) {
      c.points.emplace_back(0.001f * (i % 1000), 0.001f * (i / 1000 % 1000),
                            0.001f * (i / 1000000));
      c.intensity.push_back(float(i % 100) / 99.0f);
    }
    wl::writePlyCloud(big / "dense.ply", c);
    fs::copy_file(out_ / "report.json", big / "report.json");
    MainWindow w;
    QVERIFY(wl::test::gui::showExposed(w));
    QString error;
    QVERIFY2(w.openResult(big, &error), qPrintable(error));
    auto* exports = child<ResultExportMenu>(w, "resultExport");
    QSignalSpy ended(exports, &ResultExportMenu::exportEnded);
    const fs::path dir = wl::test::scratchDir("gui_export_cancel");
    answerFileDialog(dir / "big.las", QStringLiteral("Dense cloud, LAS"));
    child<QAction>(w, "exportCloudAction")->trigger();
    QVERIFY(exports->isRunning());
    auto* cancel = child<QToolButton>(w, "exportCancelButton");
    QVERIFY(cancel->isVisible());
    QElapsedTimer t;
    t.start();
    cancel->click();
    QVERIFY(wl::test::gui::waitForSignal(ended, 5000));
    qInfo("cancel took %lld ms", t.elapsed());
    QVERIFY2(t.elapsed() < 1000, qPrintable(QString::number(t.elapsed())));
    QVERIFY(!ended.first().first().toBool());
    QVERIFY(!exports->isRunning());
    QVERIFY(!fs::exists(dir / "big.las"));
    QVERIFY(!fs::exists(dir / "big.las.frame.json"));
    QVERIFY(fs::is_empty(dir));  // no temporary file either
    QVERIFY(!cancel->isVisible());
    QVERIFY2(w.statusBar()->currentMessage().contains(QStringLiteral("cancelled")),
             qPrintable(w.statusBar()->currentMessage()));
  }

  void failedExportNamesTheFile() {
    MainWindow w;
    QVERIFY(wl::test::gui::showExposed(w));
    QString error;
    QVERIFY2(w.openResult(out_, &error), qPrintable(error));
    auto* exports = child<ResultExportMenu>(w, "resultExport");
    QSignalSpy ended(exports, &ResultExportMenu::exportEnded);
    // A folder that cannot be made: its parent is a regular file.
    const fs::path blocker = wl::test::scratchDir("gui_export_fail") / "not-a-folder";
    std::ofstream(blocker) << "x";
    const fs::path file = blocker / "t.tum";
    QString box_text;
    wl::test::gui::whenModal<QMessageBox>([&box_text](QMessageBox* b) {
      box_text = b->text();
      b->accept();
    });
    QVERIFY(exports->startExport("trajectory", file, &error));
    QVERIFY(wl::test::gui::waitForSignal(ended, 60000));
    QVERIFY(!ended.first().first().toBool());
    QVERIFY(!exports->lastError().isEmpty());
    QTRY_VERIFY_WITH_TIMEOUT(!box_text.isEmpty(), 5000);
    QVERIFY2(box_text.contains(q(file)), qPrintable(box_text));
    QVERIFY(!fs::exists(file));
  }

  void screenshotOfTheViewAtAChosenSize() {
    MainWindow w;
    QVERIFY(wl::test::gui::showExposed(w));
    QString error;
    QVERIFY2(w.openResult(out_, &error), qPrintable(error));
    wl::widgets::Viewport* view = w.viewport();
    QTRY_VERIFY_WITH_TIMEOUT(view->frameCount() > 1, 10000);
    const QSize before = view->size();
    const fs::path file = wl::test::scratchDir("gui_export_shot") / "view";  // .png is added
    wl::test::gui::whenModal<wl::gui::ViewScreenshotDialog>(
        [file](wl::gui::ViewScreenshotDialog* d) {
          d->findChild<QSpinBox*>(QStringLiteral("screenshotWidth"))->setValue(1600);
          d->findChild<QSpinBox*>(QStringLiteral("screenshotHeight"))->setValue(900);
          wl::test::gui::whenModal<QFileDialog>([file](QFileDialog* f) {
            f->selectFile(q(file));
            static_cast<QDialog*>(f)->accept();
          });
          d->accept();
        });
    child<QAction>(w, "exportScreenshotAction")->trigger();
    const fs::path png = file.string() + ".png";
    QVERIFY2(fs::exists(png), png.c_str());
    const QImage image(q(png));
    QCOMPARE(image.size(), QSize(1600, 900));
    QCOMPARE(view->size(), before);
    // The model is in the picture: it differs from the view's empty background over a
    // good part of the width and height.
    vtkRenderer* ren = view->renderer();
    const double* b = ren->GetBackground();
    const double* t = ren->GetBackground2();
    const QRect drawn = wl::gui::contentRect(image, QColor::fromRgbF(b[0], b[1], b[2]),
                                             QColor::fromRgbF(t[0], t[1], t[2]));
    QVERIFY2(drawn.width() > 400 && drawn.height() > 100,
             qPrintable(QStringLiteral("%1x%2").arg(drawn.width()).arg(drawn.height())));
    QVERIFY2(w.statusBar()->currentMessage().contains(QStringLiteral("view.png")),
             qPrintable(w.statusBar()->currentMessage()));
  }

 private:
  fs::path out_;
};

QTEST_MAIN(TestGuiExport)
#include "test_gui_export.moc"
