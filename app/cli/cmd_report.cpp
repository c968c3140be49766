// waterline-cli report RESULT_DIR|PROJECT.wlproj --out REPORT.pdf: the PDF inspection
// report of a reconstruction (docs/cli.md "report"), the same pages as the GUI's File >
// Export Report (app/report). Qt runs with its offscreen platform here (fonts, the PDF
// writer; no window); the model views are rendered by VTK through GLX when an X display
// is available and left out, with a note in the report and on stderr, when not.
#include <QByteArray>
#include <QGuiApplication>
#include <QString>
#include <iostream>
#include <memory>
#include <string>

#include "app/cli/command_registry.hpp"
#include "app/report/report_writer.hpp"
#include "core/common/version.hpp"

namespace {

struct Options {
  std::string input, out;
  bool no_views = false;
};

// Qt's own chatter (QStandardPaths on XDG_RUNTIME_DIR, font fallbacks) is not the
// command's output; real failures reach the user through exceptions.
void quietQtMessages(QtMsgType type, const QMessageLogContext&, const QString& msg) {
  if (type == QtCriticalMsg || type == QtFatalMsg)
    std::cerr << "waterline-cli: Qt: " << msg.toStdString() << "\n";
}

int run(const Options& o) {
  qputenv("QT_QPA_PLATFORM", "offscreen");  // never a window, with or without a display
  qInstallMessageHandler(quietQtMessages);
  static int argc = 1;
  static char name[] = "waterline-cli";
  static char* argv[] = {name, nullptr};
  QGuiApplication app(argc, argv);
  wl::report::ReportOptions options;
  options.generator = QStringLiteral("waterline-cli %1").arg(QLatin1String(wl::kVersion));
  options.views = !o.no_views;
  const wl::report::ReportSummary s = wl::report::writeReport(o.input, o.out, options);
  if (!s.views_note.isEmpty() && !o.no_views)
    std::cerr << "report: the model views were left out: " << s.views_note.toStdString()
              << " (run under xvfb-run for them)\n";
  std::cout << "wrote " << o.out << " (" << s.pages << " pages, " << s.bytes << " bytes, "
            << s.views << " model views)\n";
  return wl::cli::kOk;
}

const bool registered = wl::cli::registerCommand(
    {"report", "Write the PDF inspection report of a result folder or project",
     [](CLI::App& sub) -> wl::cli::Runner {
       auto o = std::make_shared<Options>();
       sub.add_option("result", o->input,
                      "reconstruction output folder (with report.json), or a project file "
                      "(.wlproj): its result folder and extrinsics history")
           ->required();
       sub.add_option("--out", o->out, "the PDF to write (written atomically)")->required();
       sub.add_flag("--no-views", o->no_views,
                    "leave the model views out (they need an X display with GLX)");
       return [o] { return run(*o); };
     }});

}  // namespace
