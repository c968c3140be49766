// waterline: the GUI. waterline [MISSION_DIR | SCAN_DIR] [--demo] [--screenshot FILE.png]
#include <QApplication>
#include <QCommandLineParser>
#include <QLibraryInfo>
#include <QLocale>
#include <QScreen>
#include <QTranslator>
#include <cstdio>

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

}  // namespace

int main(int argc, char** argv) {
  wl::widgets::setDefaultSurfaceFormat();  // before QApplication (ARCHITECTURE.md)
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("waterline"));
  QApplication::setOrganizationName(QStringLiteral("Waterline"));
  QApplication::setApplicationVersion(QString::fromLatin1(wl::kVersion));
  QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/waterline.svg")));
  QApplication::setDesktopFileName(QStringLiteral("org.waterline.Waterline"));
  installTranslators(app);

  QCommandLineParser parser;
  parser.setApplicationDescription(QApplication::translate("main", "Inspection workbench for partially submerged marine structures."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("input"), QApplication::translate("main", "Mission directory or folder of scans (PCD, PLY, KITTI .bin)."), QStringLiteral("[INPUT]"));
  const QCommandLineOption demo(QStringLiteral("demo"), QApplication::translate("main", "Open the demo input."));
  const QCommandLineOption shot(QStringLiteral("screenshot"), QApplication::translate("main", "Render the window once the input is shown, save it as PNG and exit."), QStringLiteral("FILE.png"));
  const QCommandLineOption scan(QStringLiteral("scan"), QApplication::translate("main", "Show scan N (1-based) first."), QStringLiteral("N"));
  const QCommandLineOption colour(QStringLiteral("colour-by"), QApplication::translate("main", "Colour points by height, intensity or uniform."), QStringLiteral("MODE"));
  const QCommandLineOption size(QStringLiteral("window-size"), QApplication::translate("main", "Window size for the screenshot, e.g. 1280x800."), QStringLiteral("WxH"), QStringLiteral("1280x800"));
  const QCommandLineOption accumulate(QStringLiteral("accumulate"), QApplication::translate("main", "Show all scans up to the current one merged."));
  const QCommandLineOption point_size(QStringLiteral("point-size"), QApplication::translate("main", "Point size in pixels."), QStringLiteral("PX"));
  for (const auto* o : {&demo, &shot, &scan, &colour, &size, &accumulate, &point_size}) parser.addOption(*o);
  parser.process(app);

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

  if (!input.empty()) {
    QString error;
    const int first_scan = parser.isSet(scan) ? parser.value(scan).toInt() - 1 : 0;
    if (!window.openInput(input, &error, first_scan)) {
      if (parser.isSet(shot)) return fail(error, 3);
      std::fprintf(stderr, "waterline: %s\n", qPrintable(error));
    }
  }
  window.show();

  if (parser.isSet(shot)) {
    const QString err = wl::gui::saveWindowScreenshot(&window, window.viewport(), parser.value(shot));
    if (!err.isEmpty()) return fail(err, 4);
    if (!window.lastLoadError().isEmpty()) return fail(window.lastLoadError(), 3);
    return 0;
  }
  return QApplication::exec();
}
