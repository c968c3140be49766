// waterline: the GUI. waterline [MISSION_DIR | SCAN_DIR] [--demo] [--screenshot FILE.png]
// --demo opens the demo mission and reconstructs it in the background (the README's main
// command shows a reconstruction, not raw scans); with --screenshot the window is saved
// once that reconstruction is shown.
#include <QApplication>
#include <QElapsedTimer>
#include <QCommandLineParser>
#include <QLibraryInfo>
#include <QLocale>
#include <QScreen>
#include <QTranslator>
#include <cstdio>
#include <string>

#include "app/gui/demo_source.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/project_document.hpp"
#include "app/gui/screenshot.hpp"
#include "core/common/version.hpp"
#include "widgets/surface_format.hpp"
#include "widgets/viewport.hpp"

namespace {

void installTranslators(QApplication& app) {
  auto* qt = new QTranslator(&app);
  if (qt->load(QLocale(), QStringLiteral("qtbase"), QStringLiteral("_"),
               QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    QApplication::installTranslator(qt);
  auto* ours = new QTranslator(&app);
  if (ours->load(QLocale(), QStringLiteral("waterline"), QStringLiteral("_"), QStringLiteral(":/i18n")))
    QApplication::installTranslator(ours);
}

int fail(const QString& message, int code) {
  std::fprintf(stderr, "waterline: %s\n", qPrintable(message));
  return code;
}

struct Options {
  QCommandLineOption demo{QStringLiteral("demo"), QCoreApplication::translate("main", "Open the demo input.")};
  QCommandLineOption shot{QStringLiteral("screenshot"), QCoreApplication::translate("main", "Render the window once the input is shown, save it as PNG and exit."), QStringLiteral("FILE.png")};
  QCommandLineOption scan{QStringLiteral("scan"), QCoreApplication::translate("main", "Show scan N (1-based) first."), QStringLiteral("N")};
  QCommandLineOption colour{QStringLiteral("colour-by"), QCoreApplication::translate("main", "Colour points by height, intensity or uniform."), QStringLiteral("MODE")};
  QCommandLineOption size{QStringLiteral("window-size"), QCoreApplication::translate("main", "Window size for the screenshot, e.g. 1280x800."), QStringLiteral("WxH"), QStringLiteral("1280x800")};
  QCommandLineOption accumulate{QStringLiteral("accumulate"), QCoreApplication::translate("main", "Show all scans up to the current one merged.")};
  QCommandLineOption point_size{QStringLiteral("point-size"), QCoreApplication::translate("main", "Point size in pixels."), QStringLiteral("PX")};
  QCommandLineOption reconstruct{QStringLiteral("reconstruct"), QCoreApplication::translate("main", "Reconstruct the input in the background once it is open (always on with --demo).")};

  void addTo(QCommandLineParser& parser) const {
    parser.setApplicationDescription(QCoreApplication::translate("main", "Inspection workbench for partially submerged marine structures."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("input"), QCoreApplication::translate("main", "Mission directory or folder of scans (PCD, PLY, KITTI .bin)."), QStringLiteral("[INPUT]"));
    for (const auto* o : {&demo, &shot, &scan, &colour, &size, &accumulate, &point_size, &reconstruct}) parser.addOption(*o);
  }
};

void setApplicationInfo() {
  QCoreApplication::setApplicationName(QStringLiteral("waterline"));
  QCoreApplication::setOrganizationName(QStringLiteral("Waterline"));
  QCoreApplication::setApplicationVersion(QString::fromLatin1(wl::kVersion));
}

// --help and --version need no display: answer them before a QApplication exists.
bool wantsHelpOrVersion(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help" || a == "--help-all" || a == "-v" || a == "--version") return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (wantsHelpOrVersion(argc, argv)) {
    QCoreApplication core(argc, argv);
    setApplicationInfo();
    QCommandLineParser parser;
    Options().addTo(parser);
    parser.process(core);  // prints and exits
    return 0;
  }
  wl::widgets::setDefaultSurfaceFormat();  // before QApplication (ARCHITECTURE.md)
  QApplication app(argc, argv);
  setApplicationInfo();
  QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/waterline.svg")));
  QApplication::setDesktopFileName(QStringLiteral("org.waterline.Waterline"));
  installTranslators(app);

  QCommandLineParser parser;
  const Options opt;
  opt.addTo(parser);
  parser.process(app);
  const auto& [demo, shot, scan, colour, size, accumulate, point_size, reconstruct] = opt;

  std::filesystem::path input;
  if (parser.isSet(demo)) {
    try {
      input = wl::gui::demoInput();
    } catch (const std::exception& e) {
      return fail(QString::fromStdString(e.what()), 3);
    }
  } else if (!parser.positionalArguments().isEmpty()) {
    input = parser.positionalArguments().first().toStdString();
  }

  wl::gui::MainWindow window;
  if (parser.isSet(shot)) {
    const QStringList wh = parser.value(size).split(QLatin1Char('x'));
    if (wh.size() != 2 || wh[0].toInt() < 64 || wh[1].toInt() < 64)
      return fail(QStringLiteral("--window-size wants WxH, e.g. 1280x800"), 2);
    window.resize(wh[0].toInt(), wh[1].toInt());
  }
  wl::gui::ProjectDocument* doc = window.document();
  if (parser.isSet(point_size)) doc->setPointSize(parser.value(point_size).toDouble());
  if (parser.isSet(colour)) {
    const QString c = parser.value(colour);
    if (c == QLatin1String("height")) doc->setColouring(wl::widgets::CloudColouring::Height);
    else if (c == QLatin1String("intensity")) doc->setColouring(wl::widgets::CloudColouring::Intensity);
    else if (c == QLatin1String("uniform")) doc->setColouring(wl::widgets::CloudColouring::Uniform);
    else return fail(QStringLiteral("--colour-by wants height, intensity or uniform, not %1").arg(c), 2);
  }
  if (parser.isSet(accumulate)) doc->setAccumulate(true);
  doc->undoStack()->setClean();  // command-line choices are the starting point, not edits

  bool reconstructing = false;
  if (!input.empty()) {
    QString error;
    const int first_scan = parser.isSet(scan) ? parser.value(scan).toInt() - 1 : 0;
    if (!window.openInput(input, &error, first_scan)) {
      if (parser.isSet(shot)) return fail(error, 3);
      std::fprintf(stderr, "waterline: %s\n", qPrintable(error));
    } else if (parser.isSet(demo) || parser.isSet(reconstruct)) {
      window.setDemoInput(parser.isSet(demo));
      reconstructing = window.startReconstruction();
    }
  }
  window.show();

  if (parser.isSet(shot)) {
    if (reconstructing) {
      // The screenshot shows the reconstruction: wait for it (the stage cache makes a
      // second run take seconds).
      constexpr qint64 kReconstructTimeoutMs = 30 * 60 * 1000;
      QElapsedTimer timer;
      timer.start();
      while (window.isReconstructing() && timer.elapsed() < kReconstructTimeoutMs)
        QApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 100);
      QApplication::processEvents();
      if (window.isReconstructing()) return fail(QStringLiteral("the reconstruction did not finish within 30 minutes"), 4);
      if (!window.lastReconstructError().isEmpty())
        return fail(QStringLiteral("reconstruction failed: %1").arg(window.lastReconstructError()), 4);
    }
    const QString err = wl::gui::saveWindowScreenshot(&window, window.viewport(), parser.value(shot));
    if (!err.isEmpty()) return fail(err, 4);
    if (!window.lastLoadError().isEmpty()) return fail(window.lastLoadError(), 3);
    return 0;
  }
  return QApplication::exec();
}
