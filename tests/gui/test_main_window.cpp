// The real MainWindow driven with QTest input under Xvfb: opening a scan folder, the scan
// slider, colouring, undo of point-size edits, accumulation, a bad file, and the
// `waterline --screenshot` process.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenuBar>
#include <QProcess>
#include <QSlider>
#include <QSpinBox>
#include <QTranslator>
#include <fstream>

#include "app/gui/language.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/preferences_dialog.hpp"
#include "app/gui/project_document.hpp"
#include "core/io/pcd.hpp"
#include "tests/common/test_support.hpp"
#include "tests/gui/gui_fixture.hpp"
#include "tests/widgets/viewport_test_support.hpp"
#include "widgets/cloud_layer.hpp"

using wl::gui::MainWindow;
using wl::gui::PreferencesDialog;
using wl::gui::savedLanguage;
using wl::gui::saveLanguage;
using wl::test::gui::child;
using wl::test::gui::grabViewport;
using wl::test::gui::showExposed;

namespace {

// Scan i: a 20 x 20 grid (400 points) plus i*100 extra points on a line, heights rising
// along x, intensity falling along x (so height and intensity colourings differ).
wl::PointCloud syntheticScan(int i) {
  wl::PointCloud c;
  for (int a = 0; a < 20; ++a)
    for (int b = 0; b < 20; ++b) {
      c.points.emplace_back(a * 0.1f, b * 0.1f, a * 0.05f);
      c.intensity.push_back(static_cast<float>(19 - a));
    }
  for (int k = 0; k < i * 100; ++k) {
    c.points.emplace_back(k * 0.01f, -0.5f, 0.5f);
    c.intensity.push_back(5.f);
  }
  return c;
}

std::size_t syntheticSize(int i) { return 400 + static_cast<std::size_t>(i) * 100; }

std::filesystem::path writeScanFolder(const std::string& name, int scans) {
  const auto dir = wl::test::scratchDir(name);
  std::ofstream times(dir / "timestamps.txt");
  for (int i = 0; i < scans; ++i) {
    char file[32];
    std::snprintf(file, sizeof file, "scan_%03d.pcd", i);
    wl::writePcd(dir / file, syntheticScan(i));
    times << 100.0 + 0.1 * i << "\n";
  }
  return dir;
}

// The layer that draws the current scan.
wl::widgets::CloudLayer* scanLayer(const MainWindow& w) {
  return child<wl::widgets::CloudLayer>(w, "scanLayer");
}

}  // namespace

class TestMainWindow : public QObject {
  Q_OBJECT
 public:
  static void initMain() { wl::test::gui::prepareApplication(); }

 private slots:
  void initTestCase() { wl::test::gui::isolateSettings(); }

  void opensAScanFolder() {
    const auto dir = writeScanFolder("gui_open", 3);
    MainWindow w;
    QVERIFY(showExposed(w, QSize(900, 600)));
    QString error;
    QVERIFY2(w.openInput(dir, &error), qPrintable(error));
    QCOMPARE(w.document()->scanCount(), std::size_t{3});
    QCOMPARE(scanLayer(w)->pointCount(), syntheticSize(0));
    QCOMPARE(child<QSlider>(w, "scanSlider")->maximum(), 2);
    auto* count = child<QLabel>(w, "pointCount");
    QVERIFY2(count->text().contains("400"), qPrintable(count->text()));
    QVERIFY2(child<QLabel>(w, "scanTime")->text().contains("100.000"),
             qPrintable(child<QLabel>(w, "scanTime")->text()));
  }

  void sliderAndSpinBoxMoveTheScan() {
    const auto dir = writeScanFolder("gui_slider", 3);
    MainWindow w;
    QVERIFY(showExposed(w, QSize(900, 600)));
    QVERIFY(w.openInput(dir));
    QSlider* slider = child<QSlider>(w, "scanSlider");
    slider->setFocus();
    QTest::keyClick(slider, Qt::Key_Right);
    QCOMPARE(w.document()->view().current_scan, 1);
    QCOMPARE(scanLayer(w)->pointCount(), syntheticSize(1));
    QVERIFY(child<QLabel>(w, "scanTime")->text().contains("100.100"));
    QCOMPARE(child<QSpinBox>(w, "scanSpin")->value(), 2);
    QTest::keyClick(child<QSpinBox>(w, "scanSpin"), Qt::Key_Up);  // spin box counts from 1
    QCOMPARE(w.document()->view().current_scan, 2);
    QCOMPARE(slider->value(), 2);
    QCOMPARE(scanLayer(w)->pointCount(), syntheticSize(2));
    QVERIFY(!w.document()->isModified());  // navigation is not an edit
  }

  void colouringChangesTheRenderedImage() {
    const auto dir = writeScanFolder("gui_colour", 1);
    MainWindow w;
    QVERIFY(showExposed(w, QSize(900, 600)));
    QVERIFY(w.openInput(dir));
    w.document()->setPointSize(6);
    const QImage by_height = grabViewport(w);
    QComboBox* box = child<QComboBox>(w, "colouring");
    box->setFocus();
    QTest::keyClick(box, Qt::Key_Down);  // Height -> Intensity (activated)
    QCOMPARE(scanLayer(w)->colouring(), wl::widgets::CloudColouring::Intensity);
    const QImage by_intensity = grabViewport(w);
    const auto d = wl::test::compareImages(by_height, by_intensity);
    // The 400 grid points cover a few % of the view at 6 px; their colours flip end to end.
    QVERIFY2(d.share_different > 0.005, qPrintable(QString::number(d.share_different)));
    w.document()->undoStack()->undo();
    QCOMPARE(box->currentIndex(), 0);
    QCOMPARE(scanLayer(w)->colouring(), wl::widgets::CloudColouring::Height);
  }

  void pointSizeEditsMergeAndUndo() {
    const auto dir = writeScanFolder("gui_undo", 1);
    MainWindow w;
    QVERIFY(showExposed(w));
    QVERIFY(w.openInput(dir));
    QDoubleSpinBox* spin = child<QDoubleSpinBox>(w, "pointSize");
    const double start = spin->value();
    QCOMPARE(scanLayer(w)->pointSize(), start);
    spin->setFocus();
    for (int i = 0; i < 3; ++i) QTest::keyClick(spin, Qt::Key_Up);  // 3 x 0.5 px
    QCOMPARE(scanLayer(w)->pointSize(), start + 1.5);
    QCOMPARE(w.document()->undoStack()->count(), 1);  // merged into one step
    QVERIFY(w.document()->isModified());
    QVERIFY(w.isWindowModified());
    w.document()->undoStack()->undo();
    QCOMPARE(scanLayer(w)->pointSize(), start);
    QCOMPARE(spin->value(), start);
    QVERIFY(!w.document()->isModified());
    w.document()->undoStack()->redo();
    QCOMPARE(scanLayer(w)->pointSize(), start + 1.5);
  }

  void accumulateMergesScansSoFar() {
    const auto dir = writeScanFolder("gui_accumulate", 3);
    MainWindow w;
    QVERIFY(showExposed(w));
    QVERIFY(w.openInput(dir, nullptr, 2));
    QCOMPARE(scanLayer(w)->pointCount(), syntheticSize(2));
    QTest::mouseClick(child<QCheckBox>(w, "accumulate"), Qt::LeftButton);
    QVERIFY(w.document()->view().accumulate);
    QCOMPARE(scanLayer(w)->pointCount(), syntheticSize(0) + syntheticSize(1) + syntheticSize(2));
    w.document()->setCurrentScan(1);
    QCOMPARE(scanLayer(w)->pointCount(), syntheticSize(0) + syntheticSize(1));
  }

  void badScanFileIsReportedNotFatal() {
    const auto dir = writeScanFolder("gui_bad", 2);
    {
      std::ofstream bad(dir / "scan_001.pcd", std::ios::trunc);  // header cut short
      bad << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\n";
    }
    MainWindow w;
    QVERIFY(showExposed(w));
    QString error;
    const bool opened = w.openInput(dir, &error);
    if (!opened && w.document()->scanCount() == 0) {
      // The reader refused the folder at open: the error must name the bad file.
      QVERIFY2(error.contains("scan_001.pcd"), qPrintable(error));
      return;
    }
    w.document()->setCurrentScan(1);
    QVERIFY2(w.lastLoadError().contains("scan_001.pcd"), qPrintable(w.lastLoadError()));
    QCOMPARE(scanLayer(w)->pointCount(), std::size_t{0});
    w.document()->setCurrentScan(0);  // the good scan shows again
    QVERIFY(w.lastLoadError().isEmpty());
    QCOMPARE(scanLayer(w)->pointCount(), syntheticSize(0));
  }

  void screenshotProcessWritesAPng_data() {
    QTest::addColumn<QString>("input");
    QTest::addColumn<QStringList>("extra");
    QTest::newRow("synthetic") << QString::fromStdString(writeScanFolder("gui_shot", 2).string())
                               << QStringList{};
    const auto real = wl::test::dataDir() / "pcl_testdata";
    if (std::filesystem::exists(real / "car6.pcd") || wl::test::runningInCI())
      QTest::newRow("real pcl_testdata") << QString::fromStdString(real.string()) << QStringList{};
  }

  void screenshotProcessWritesAPng() {
    QFETCH(QString, input);
    QFETCH(QStringList, extra);
    const auto out =
        wl::test::scratchDir(std::string("gui_shot_out_") + QTest::currentDataTag()) / "shot.png";
    QProcess proc;
    proc.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    proc.start(QStringLiteral(WATERLINE_BINARY_DIR "/bin/waterline"),
               QStringList{input, "--screenshot", QString::fromStdString(out.string()),
                           "--window-size", "800x600"} +
                   extra);
    QVERIFY(proc.waitForFinished(60000));
    QCOMPARE(proc.exitStatus(), QProcess::NormalExit);
    QCOMPARE(proc.exitCode(), 0);
    QVERIFY(std::filesystem::file_size(out) > 1000);
    const QImage img(QString::fromStdString(out.string()));
    QCOMPARE(img.size(), QSize(800, 600));
    // The viewport is not blank: its middle has more than the two background colours.
    QSet<QRgb> colours;
    for (int y = 100; y < 500; y += 3)
      for (int x = 100; x < 700; x += 3) colours.insert(img.pixel(x, y));
    QVERIFY2(colours.size() > 20, qPrintable(QString::number(colours.size())));
  }

  void germanTranslationApplies() {
    // The .qm compiled from translations/waterline_de.ts by qt_add_translations.
    QTranslator de;
    QVERIFY(de.load(QStringLiteral(WATERLINE_BINARY_DIR "/app/gui/waterline_de.qm")));
    QCoreApplication::installTranslator(&de);
    {
      MainWindow w;
      QStringList menus;
      for (QAction* a : w.menuBar()->actions()) menus << a->text();
      QVERIFY2(menus.contains("&Datei") && menus.contains("&Bearbeiten"),
               qPrintable(menus.join(",")));
      QCOMPARE(child<QComboBox>(w, "colouring")->itemText(0), QStringLiteral("Höhe"));
    }
    QCoreApplication::removeTranslator(&de);
  }

  // --lang chooses one run's language (its --help is translated), an unknown code is exit
  // 2, and Edit > Preferences saves the choice for the next start.
  void languageOptionAndPreferences() {
    auto run = [](const QStringList& args, int* code) {
      QProcess p;
      p.start(QStringLiteral(WATERLINE_BINARY_DIR "/bin/waterline"), args);
      if (!p.waitForFinished(60000)) return QStringLiteral("(timed out)");
      *code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
      return QString::fromUtf8(p.readAllStandardOutput() + p.readAllStandardError());
    };
    int code = -1;
    const QString de = run({"--lang", "de", "--help"}, &code);
    QCOMPARE(code, 0);
    QVERIFY2(de.contains(QStringLiteral("Die Demo-Eingabe öffnen.")), qPrintable(de));
    const QString en = run({"--lang=en", "--help"}, &code);
    QCOMPARE(code, 0);
    QVERIFY2(en.contains(QStringLiteral("Open the demo input.")), qPrintable(en));
    const QString bad = run({"--lang", "xx", "--help"}, &code);
    QCOMPARE(code, 2);
    QVERIFY2(bad.contains(QStringLiteral("'xx'")), qPrintable(bad));

    MainWindow w;
    QVERIFY(w.findChild<QAction*>(QStringLiteral("actionPreferences")));
    PreferencesDialog dialog;
    auto* combo = dialog.findChild<QComboBox*>(QStringLiteral("languageCombo"));
    QVERIFY(combo);
    QCOMPARE(combo->count(), 3);
    combo->setCurrentIndex(combo->findData(QStringLiteral("de")));
    dialog.accept();
    QCOMPARE(savedLanguage(), QStringLiteral("de"));
    PreferencesDialog again;  // shows the saved choice
    QCOMPARE(again.findChild<QComboBox*>(QStringLiteral("languageCombo"))->currentData().toString(),
             QStringLiteral("de"));
    saveLanguage(QStringLiteral("system"));
    QCOMPARE(savedLanguage(), QStringLiteral("system"));
  }

  void applicationIconLoads() {
    // resources/waterline.qrc, rendered by Qt's SVG plugin (libqt6svg6).
    const QIcon icon(QStringLiteral(":/icons/waterline.svg"));
    QVERIFY(QFile::exists(":/icons/waterline.svg"));
    const QImage img = icon.pixmap(64, 64).toImage();
    QVERIFY2(!img.isNull() && img.width() == 64,
             "the SVG icon did not render (is libqt6svg6 installed?)");
    QVERIFY(img.pixelColor(32, 20).alpha() > 0);
  }

  void helpNeedsNoDisplay() {
    QProcess proc;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("DISPLAY");
    proc.setProcessEnvironment(env);
    proc.start(QStringLiteral(WATERLINE_BINARY_DIR "/bin/waterline"), QStringList{"--help"});
    QVERIFY(proc.waitForFinished(30000));
    QCOMPARE(proc.exitCode(), 0);
    QVERIFY(proc.readAllStandardOutput().contains("--screenshot"));
  }

  void screenshotOfMissingInputFails() {
    QProcess proc;
    proc.start(QStringLiteral(WATERLINE_BINARY_DIR "/bin/waterline"),
               QStringList{"/nonexistent/folder", "--screenshot", "/tmp/never.png"});
    QVERIFY(proc.waitForFinished(60000));
    QVERIFY(proc.exitCode() != 0);
    QVERIFY(!QFile::exists("/tmp/never.png"));
  }
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
