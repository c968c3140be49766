// waterline: the GUI. waterline [PROJECT.wlproj | MISSION_DIR | SCAN_DIR | RESULT_DIR] [--demo]
// [--screenshot FILE.png]
// --demo opens the demo mission and reconstructs it in the background (the README's main
// command shows a reconstruction, not raw scans); with --screenshot the window is saved
// once that reconstruction is shown. A RESULT_DIR (reconstruction outputs, e.g. of
// `waterline-cli reconstruct --out DIR`) opens straight into the Layers dock; --layers,
// --occupancy-threshold and --view choose what it shows (docs/cli.md, "waterline"). A
// project file opens with everything it holds. Started without an input after a session
// that did not exit cleanly, it offers that session's autosave back.
#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QLocale>
#include <QScreen>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "app/gui/demo_source.hpp"
#include "app/gui/language.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/project_document.hpp"
#include "app/gui/project_session.hpp"
#include "app/gui/result_view.hpp"
#include "app/gui/screenshot.hpp"
#include "core/common/version.hpp"
#include "core/io/read_cloud.hpp"
#include "core/project/project_file.hpp"
#include "core/surface/poisson.hpp"
#include "widgets/surface_format.hpp"
#include "widgets/viewport.hpp"

namespace {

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
                                  "map, dense, trajectory, occupancy, mesh, tuning)."),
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
  QCommandLineOption by_source{
      QStringLiteral("colour-by-source"),
      QCoreApplication::translate("main",
                                  "Colour the dense cloud, occupancy and mesh layers by source: "
                                  "LiDAR blue, sonar red, voxels of both amber.")};
  QCommandLineOption shot_view{
      QStringLiteral("screenshot-viewport"),
      QCoreApplication::translate(
          "main", "With --screenshot: save only the 3-D view, cropped to what is drawn.")};
  // Read from argv before the parser exists (its help text is translated); declared here
  // so that --help lists it and the parser accepts it.
  QCommandLineOption lang{
      QStringLiteral("lang"),
      QCoreApplication::translate("main",
                                  "Language of this run: en, de or system (default: the "
                                  "choice of Edit > Preferences, else the system's)."),
      QStringLiteral("CODE")};

  void addTo(QCommandLineParser& parser) const {
    parser.setApplicationDescription(QCoreApplication::translate(
        "main", "Inspection workbench for partially submerged marine structures."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(
        QStringLiteral("input"),
        QCoreApplication::translate("main",
                                    "Project file (.wlproj), mission directory, folder of scans "
                                    "(PCD, PLY, KITTI .bin) or reconstruction result folder."),
        QStringLiteral("[INPUT]"));
    for (const auto* o :
         {&demo, &shot, &scan, &colour, &size, &accumulate, &point_size, &reconstruct, &layers,
          &threshold, &view, &frame, &z_down, &by_source, &shot_view, &lang})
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

// A usage or input error: its message and the exit code (docs/cli.md, "waterline").
struct Failure {
  QString message;
  int code = 2;
};

// What a result shows (--layers, --occupancy-threshold, --view, --frame, --z-down,
// --colour-by-source):
// parsed before any window, so bad usage exits 2 at once.
std::optional<Failure> parseViewOptions(const QCommandLineParser& parser, const Options& opt,
                                        wl::gui::ResultViewOptions& out) {
  if (parser.isSet(opt.layers)) {
    QStringList keys;
    if (const QString e = wl::gui::parseLayerList(parser.value(opt.layers), &keys); !e.isEmpty())
      return Failure{e, 2};
    out.layers = keys;
  }
  if (parser.isSet(opt.threshold)) {
    double p = 0;
    if (const QString e = wl::gui::parseThreshold(parser.value(opt.threshold), &p); !e.isEmpty())
      return Failure{e, 2};
    out.occupancy_threshold = p;
  }
  if (parser.isSet(opt.view)) {
    wl::widgets::ViewPreset preset{};
    if (const QString e = wl::gui::parseViewPreset(parser.value(opt.view), &preset); !e.isEmpty())
      return Failure{e, 2};
    out.view = preset;
  }
  if (parser.isSet(opt.frame)) {
    QStringList keys;
    if (const QString e = wl::gui::parseLayerList(parser.value(opt.frame), &keys); !e.isEmpty())
      return Failure{QString(e).replace(QStringLiteral("--layers"), QStringLiteral("--frame")), 2};
    out.frame = keys;
  }
  out.z_down = parser.isSet(opt.z_down);
  out.colour_by_source = parser.isSet(opt.by_source);
  if (parser.isSet(opt.shot_view) && !parser.isSet(opt.shot))
    return Failure{QStringLiteral("--screenshot-viewport needs --screenshot FILE.png"), 2};
  return std::nullopt;
}

bool any(const wl::gui::ResultViewOptions& v) {
  return v.layers || v.occupancy_threshold || v.view || v.frame || v.z_down || v.colour_by_source;
}

// The input named on the command line: the demo mission, the first positional argument,
// or none.
std::optional<Failure> resolveInput(const QCommandLineParser& parser, const Options& opt,
                                    std::filesystem::path& input) {
  if (parser.isSet(opt.demo)) {
    try {
      input = wl::gui::demoInput();
    } catch (const std::exception& e) {
      return Failure{QString::fromStdString(e.what()), 3};
    }
  } else if (!parser.positionalArguments().isEmpty()) {
    input = parser.positionalArguments().first().toStdString();
  }
  return std::nullopt;
}

// The window size of a screenshot, the docks it leaves out, and the scan display
// (--colour-by, --point-size, --accumulate) as the document's starting point, not edits.
std::optional<Failure> applyDisplayOptions(const QCommandLineParser& parser, const Options& opt,
                                           wl::gui::MainWindow& window) {
  if (parser.isSet(opt.shot_view)) {
    // Not in the picture: the view gets the whole window.
    window.layersDock()->hide();
    window.reconstructDock()->hide();
  }
  if (parser.isSet(opt.shot)) {
    const QStringList wh = parser.value(opt.size).split(QLatin1Char('x'));
    if (wh.size() != 2 || wh[0].toInt() < 64 || wh[1].toInt() < 64)
      return Failure{QStringLiteral("--window-size wants WxH, e.g. 1280x800"), 2};
    window.resize(wh[0].toInt(), wh[1].toInt());
  }
  wl::gui::ProjectDocument* doc = window.document();
  if (parser.isSet(opt.point_size)) doc->setPointSize(parser.value(opt.point_size).toDouble());
  if (parser.isSet(opt.colour)) {
    const QString c = parser.value(opt.colour);
    if (c == QLatin1String("height"))
      doc->setColouring(wl::widgets::CloudColouring::Height);
    else if (c == QLatin1String("intensity"))
      doc->setColouring(wl::widgets::CloudColouring::Intensity);
    else if (c == QLatin1String("uniform"))
      doc->setColouring(wl::widgets::CloudColouring::Uniform);
    else
      return Failure{
          QStringLiteral("--colour-by wants height, intensity or uniform, not %1").arg(c), 2};
  }
  if (parser.isSet(opt.accumulate)) doc->setAccumulate(true);
  doc->undoStack()->setClean();
  return std::nullopt;
}

// Opens the input: a result folder into the Layers dock, a mission or scan folder at
// --scan, reconstructing it in the background with --demo or --reconstruct. A failed
// open is fatal (exit 3) only for a screenshot; the window then shows the error.
// reconstructing: whether a reconstruction was started.
std::optional<Failure> openInput(const QCommandLineParser& parser, const Options& opt,
                                 const std::filesystem::path& input, bool result_input,
                                 wl::gui::MainWindow& window, bool& reconstructing) {
  reconstructing = false;
  if (input.empty()) return std::nullopt;
  QString error;
  bool opened = false;
  if (result_input) {
    opened = window.openResult(input, &error);
  } else if (wl::lowercaseExtension(input) == wl::kProjectExtension) {
    opened = window.session()->openProject(input, &error);
    if (opened && parser.isSet(opt.reconstruct)) reconstructing = window.startReconstruction();
  } else {
    const int first_scan = parser.isSet(opt.scan) ? parser.value(opt.scan).toInt() - 1 : 0;
    opened = window.openInput(input, &error, first_scan);
    if (opened && (parser.isSet(opt.demo) || parser.isSet(opt.reconstruct))) {
      window.setDemoInput(parser.isSet(opt.demo));
      reconstructing = window.startReconstruction();
    }
  }
  if (!opened) {
    if (parser.isSet(opt.shot)) return Failure{error, 3};
    std::fprintf(stderr, "waterline: %s\n", qPrintable(error));
  }
  return std::nullopt;
}

// Applies the view options to the result shown; 0, or the exit code of what was wrong
// (printed).
int applyView(wl::gui::MainWindow& window, const wl::gui::ResultViewOptions& view_options) {
  const wl::gui::ResultViewStatus st = wl::gui::applyResultView(window, view_options);
  if (st.exit_code == 0) return 0;
  std::fprintf(stderr, "waterline: %s\n", qPrintable(st.error));
  return st.exit_code;
}

// --screenshot: waits for a reconstruction that was started (the stage cache makes a
// second run take seconds), applies the view options, saves the window or the cropped
// viewport. Returns the exit code.
int takeScreenshot(const QCommandLineParser& parser, const Options& opt,
                   wl::gui::MainWindow& window, const wl::gui::ResultViewOptions& view_options,
                   bool reconstructing) {
  if (reconstructing) {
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
    if (any(view_options))
      if (const int code = applyView(window, view_options); code != 0) return code;
  }
  const QString err =
      parser.isSet(opt.shot_view)
          ? wl::gui::saveViewportScreenshot(&window, window.viewport(), parser.value(opt.shot))
          : wl::gui::saveWindowScreenshot(&window, window.viewport(), parser.value(opt.shot));
  if (!err.isEmpty()) return fail(err, 4);
  if (!window.lastLoadError().isEmpty()) return fail(window.lastLoadError(), 3);
  return 0;
}

// The event loop until the window closes. A cancelled Poisson solve cannot be
// interrupted and may still run on its own thread (core/surface/poisson.hpp); running
// static destructors under it crashes, so leave without them, as waterline-cli does
// after a cancel.
int runUntilClosed() {
  const int code = QApplication::exec();
  if (wl::poissonSolvesRunning() > 0) {
    std::fflush(nullptr);
    std::_Exit(code);
  }
  return code;
}

// The language of this run: --lang, else the Preferences choice (docs/cli.md, "waterline").
// An unknown code is bad usage.
std::optional<Failure> chooseLanguage(QCoreApplication& app, int argc, char** argv) {
  QString code = wl::gui::languageFromArguments(argc, argv);
  if (code.isEmpty()) code = wl::gui::savedLanguage();
  if (wl::gui::applyLanguage(app, code)) return std::nullopt;
  return Failure{QStringLiteral("--lang: unknown language '%1' (en, de or system)").arg(code), 2};
}

}  // namespace

int main(int argc, char** argv) {
  if (wantsHelpOrVersion(argc, argv)) {
    QCoreApplication core(argc, argv);
    setApplicationInfo();
    if (const auto f = chooseLanguage(core, argc, argv)) return fail(f->message, f->code);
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
  if (const auto f = chooseLanguage(app, argc, argv)) return fail(f->message, f->code);

  QCommandLineParser parser;
  const Options opt;
  opt.addTo(parser);
  parser.process(app);

  wl::gui::ResultViewOptions view_options;
  if (const auto f = parseViewOptions(parser, opt, view_options)) return fail(f->message, f->code);
  std::filesystem::path input;
  if (const auto f = resolveInput(parser, opt, input)) return fail(f->message, f->code);
  const bool result_input = !parser.isSet(opt.demo) && wl::gui::isResultFolder(input);
  if (result_input &&
      (parser.isSet(opt.reconstruct) || parser.isSet(opt.scan) || parser.isSet(opt.accumulate)))
    return fail(QStringLiteral("%1 is a reconstruction result folder: --reconstruct, --scan and "
                               "--accumulate want a mission or scan folder")
                    .arg(QString::fromStdString(input.string())),
                2);

  wl::gui::MainWindow window;
  // Every return from here is a clean exit (a crash never returns): the session marker
  // and the autosave go with it.
  struct EndSession {
    wl::gui::MainWindow& w;
    ~EndSession() { w.session()->endSession(); }
  } end_session{window};
  if (const auto f = applyDisplayOptions(parser, opt, window)) return fail(f->message, f->code);
  bool reconstructing = false;
  if (const auto f = openInput(parser, opt, input, result_input, window, reconstructing))
    return fail(f->message, f->code);
  window.show();
  QApplication::processEvents();  // laid out: the camera frames the view's real aspect

  // The view options apply to the result shown: now, or when the reconstruction ends.
  if (any(view_options) && !reconstructing) {
    const int code = applyView(window, view_options);
    if (code == 2 || (code != 0 && parser.isSet(opt.shot))) return code;
  }
  if (any(view_options) && reconstructing && !parser.isSet(opt.shot))
    QObject::connect(
        &window, &wl::gui::MainWindow::reconstructionEnded, &window,
        [&](bool ok) {
          if (ok) applyView(window, view_options);
        },
        Qt::SingleShotConnection);
  if (parser.isSet(opt.shot))
    return takeScreenshot(parser, opt, window, view_options, reconstructing);
  if (input.empty()) window.session()->offerRecovery();
  return runUntilClosed();
}
