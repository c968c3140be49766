// waterline: the GUI. waterline [MISSION_DIR | SCAN_DIR | RESULT_DIR] [--demo] [--screenshot
// FILE.png]
// --demo opens the demo mission and reconstructs it in the background (the README's main
// command shows a reconstruction, not raw scans); with --screenshot the window is saved
// once that reconstruction is shown. A RESULT_DIR (reconstruction outputs, e.g. of
// `waterline-cli reconstruct --out DIR`) opens straight into the Layers dock; --layers,
// --occupancy-threshold and --view choose what it shows (docs/cli.md, "waterline").
#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QLibraryInfo>
#include <QLocale>
#include <QScreen>
#include <QTranslator>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/gui/demo_source.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/project_document.hpp"
#include "app/gui/result_view.hpp"
#include "app/gui/screenshot.hpp"
#include "core/common/version.hpp"
#include "core/surface/poisson.hpp"
#include "widgets/surface_format.hpp"
#include "widgets/viewport.hpp"

namespace {

void installTranslators(QApplication& app) {
  auto* qt = new QTranslator(&app);
  if (qt->load(QLocale(), QStringLiteral("qtbase"), QStringLiteral("_"),
               QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    QApplication::installTranslator(qt);
  auto* ours = new QTranslator(&app);
  if (ours->load(QLocale(), QStringLiteral("waterline"), QStringLiteral("_"),
                 QStringLiteral(":/i18n")))
    QApplication::installTranslator(ours);
}

int fail(const QString& message, int code) {
  std::fprintf(stderr, "waterline: %s\n", qPrintable(message));
  return code;
}

struct Options {
  QCommandLineOption demo{QStringLiteral("demo"),
                          QCoreApplication::translate("main", "Open the demo input.")};
  QCommandLineOption shot{
      QStringLiteral("screenshot"),
      QCoreApplication::translate(
          "main", "Render the window once the input is shown, save it as PNG and exit."),
      QStringLiteral("FILE.png")};
  QCommandLineOption scan{QStringLiteral("scan"),
                          QCoreApplication::translate("main", "Show scan N (1-based) first."),
                          QStringLiteral("N")};
  QCommandLineOption colour{
      QStringLiteral("colour-by"),
      QCoreApplication::translate("main", "Colour points by height, intensity or uniform."),
      QStringLiteral("MODE")};
  QCommandLineOption size{
      QStringLiteral("window-size"),
      QCoreApplication::translate("main", "Window size for the screenshot, e.g. 1280x800."),
      QStringLiteral("WxH"), QStringLiteral("1280x800")};
  QCommandLineOption accumulate{
      QStringLiteral("accumulate"),
      QCoreApplication::translate("main", "Show all scans up to the current one merged.")};
  QCommandLineOption point_size{QStringLiteral("point-size"),
                                QCoreApplication::translate("main", "Point size in pixels."),
                                QStringLiteral("PX")};
  QCommandLineOption reconstruct{
      QStringLiteral("reconstruct"),
      QCoreApplication::translate(
          "main",
          "Reconstruct the input in the background once it is open (always on with --demo).")};
  QCommandLineOption layers{
      QStringLiteral("layers"),
      QCoreApplication::translate("main",
                                  "Show only these layers of the Layers dock (comma list of scan, "
                                  "map, dense, trajectory, occupancy, mesh)."),
      QStringLiteral("NAMES")};
  QCommandLineOption threshold{
      QStringLiteral("occupancy-threshold"),
      QCoreApplication::translate("main", "Occupied threshold slider of the voxels, in [0, 1]."),
      QStringLiteral("P")};
  QCommandLineOption view{QStringLiteral("view"),
                          QCoreApplication::translate("main", "Camera preset: iso, top or side."),
                          QStringLiteral("PRESET")};
  QCommandLineOption frame{
      QStringLiteral("frame"),
      QCoreApplication::translate(
          "main", "Point the camera at these layers, shown or not (default: the visible ones)."),
      QStringLiteral("NAMES")};
  QCommandLineOption z_down{
      QStringLiteral("z-down"),
      QCoreApplication::translate("main",
                                  "The map's z axis points down (LiDAR mounted upside down, as on "
                                  "the simulated kayak): views look from -z.")};
  QCommandLineOption shot_view{
      QStringLiteral("screenshot-viewport"),
      QCoreApplication::translate(
          "main", "With --screenshot: save only the 3-D view, cropped to what is drawn.")};

  void addTo(QCommandLineParser& parser) const {
    parser.setApplicationDescription(QCoreApplication::translate(
        "main", "Inspection workbench for partially submerged marine structures."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(
        QStringLiteral("input"),
        QCoreApplication::translate("main",
                                    "Mission directory, folder of scans (PCD, PLY, KITTI .bin) or "
                                    "reconstruction result folder."),
        QStringLiteral("[INPUT]"));
    for (const auto* o : {&demo, &shot, &scan, &colour, &size, &accumulate, &point_size,
                          &reconstruct, &layers, &threshold, &view, &frame, &z_down, &shot_view})
      parser.addOption(*o);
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
    if (a == "-h" || a == "--help" || a == "--help-all" || a == "-v" || a == "--version")
      return true;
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
  wl::widgets::setDefaultSurfaceFormat();  // before QApplication (docs/architecture.md)
  QApplication app(argc, argv);
  setApplicationInfo();
  QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/waterline.svg")));
  QApplication::setDesktopFileName(QStringLiteral("org.waterline.Waterline"));
  installTranslators(app);

  QCommandLineParser parser;
  const Options opt;
  opt.addTo(parser);
  parser.process(app);
  const auto& [demo, shot, scan, colour, size, accumulate, point_size, reconstruct, layers,
               threshold, view, frame, z_down, shot_view] = opt;

  // What a result shows: parsed before any window so bad usage exits 2 at once.
  wl::gui::ResultViewOptions view_options;
  if (parser.isSet(layers)) {
    QStringList keys;
    if (const QString e = wl::gui::parseLayerList(parser.value(layers), &keys); !e.isEmpty())
      return fail(e, 2);
    view_options.layers = keys;
  }
  if (parser.isSet(threshold)) {
    double p = 0;
    if (const QString e = wl::gui::parseThreshold(parser.value(threshold), &p); !e.isEmpty())
      return fail(e, 2);
    view_options.occupancy_threshold = p;
  }
  if (parser.isSet(view)) {
    wl::widgets::ViewPreset preset{};
    if (const QString e = wl::gui::parseViewPreset(parser.value(view), &preset); !e.isEmpty())
      return fail(e, 2);
    view_options.view = preset;
  }
  if (parser.isSet(frame)) {
    QStringList keys;
    if (const QString e = wl::gui::parseLayerList(parser.value(frame), &keys); !e.isEmpty())
      return fail(QString(e).replace(QStringLiteral("--layers"), QStringLiteral("--frame")), 2);
    view_options.frame = keys;
  }
  view_options.z_down = parser.isSet(z_down);
  if (parser.isSet(shot_view) && !parser.isSet(shot))
    return fail(QStringLiteral("--screenshot-viewport needs --screenshot FILE.png"), 2);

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

  const bool result_input = !parser.isSet(demo) && wl::gui::isResultFolder(input);
  if (result_input && (parser.isSet(reconstruct) || parser.isSet(scan) || parser.isSet(accumulate)))
    return fail(QStringLiteral("%1 is a reconstruction result folder: --reconstruct, --scan and "
                               "--accumulate want a mission or scan folder")
                    .arg(QString::fromStdString(input.string())),
                2);

  wl::gui::MainWindow window;
  if (parser.isSet(shot_view)) {
    // Not in the picture: the view gets the whole window.
    window.layersDock()->hide();
    window.reconstructDock()->hide();
  }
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
    if (c == QLatin1String("height"))
      doc->setColouring(wl::widgets::CloudColouring::Height);
    else if (c == QLatin1String("intensity"))
      doc->setColouring(wl::widgets::CloudColouring::Intensity);
    else if (c == QLatin1String("uniform"))
      doc->setColouring(wl::widgets::CloudColouring::Uniform);
    else
      return fail(QStringLiteral("--colour-by wants height, intensity or uniform, not %1").arg(c),
                  2);
  }
  if (parser.isSet(accumulate)) doc->setAccumulate(true);
  doc->undoStack()->setClean();  // command-line choices are the starting point, not edits

  bool reconstructing = false;
  if (result_input) {
    QString error;
    if (!window.openResult(input, &error)) {
      if (parser.isSet(shot)) return fail(error, 3);
      std::fprintf(stderr, "waterline: %s\n", qPrintable(error));
    }
  } else if (!input.empty()) {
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
  QApplication::processEvents();  // laid out: the camera frames the view's real aspect

  // The view options apply to the result shown: now, or when the reconstruction ends.
  const bool has_view_options = view_options.layers || view_options.occupancy_threshold ||
                                view_options.view || view_options.frame || view_options.z_down;
  auto applyView = [&]() -> int {
    const wl::gui::ResultViewStatus st = wl::gui::applyResultView(window, view_options);
    if (st.exit_code == 0) return 0;
    std::fprintf(stderr, "waterline: %s\n", qPrintable(st.error));
    return st.exit_code;
  };
  if (has_view_options && !reconstructing) {
    const int code = applyView();
    if (code == 2 || (code != 0 && parser.isSet(shot))) return code;
  }
  if (has_view_options && reconstructing && !parser.isSet(shot))
    QObject::connect(
        &window, &wl::gui::MainWindow::reconstructionEnded, &window,
        [&](bool ok) {
          if (ok) applyView();
        },
        Qt::SingleShotConnection);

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
      if (window.isReconstructing())
        return fail(QStringLiteral("the reconstruction did not finish within 30 minutes"), 4);
      if (!window.lastReconstructError().isEmpty())
        return fail(QStringLiteral("reconstruction failed: %1").arg(window.lastReconstructError()),
                    4);
      if (has_view_options)
        if (const int code = applyView(); code != 0) return code;
    }
    const QString err =
        parser.isSet(shot_view)
            ? wl::gui::saveViewportScreenshot(&window, window.viewport(), parser.value(shot))
            : wl::gui::saveWindowScreenshot(&window, window.viewport(), parser.value(shot));
    if (!err.isEmpty()) return fail(err, 4);
    if (!window.lastLoadError().isEmpty()) return fail(window.lastLoadError(), 3);
    return 0;
  }
  const int code = QApplication::exec();
  // A cancelled Poisson solve cannot be interrupted and may still run on its own thread
  // (core/surface/poisson.hpp); running static destructors under it crashes, so leave
  // without them, as waterline-cli does after a cancel.
  if (wl::poissonSolvesRunning() > 0) {
    std::fflush(nullptr);
    std::_Exit(code);
  }
  return code;
}
