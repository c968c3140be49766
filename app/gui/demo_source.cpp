#include "app/gui/demo_source.hpp"

#include <QCoreApplication>
#include <QProgressDialog>
#include <cstdlib>

#include "core/common/error.hpp"
#include "core/pipeline/demo.hpp"

#ifndef WATERLINE_DATA_DIR
#define WATERLINE_DATA_DIR "../shared/data"
#endif

namespace wl::gui {

std::filesystem::path dataDir() {
  if (const char* env = std::getenv("WATERLINE_DATA_DIR"); env && *env) return env;
  return WATERLINE_DATA_DIR;
}

std::filesystem::path demoInput() {
  // The simulated demo mission (wl::demo, shared with `waterline-cli demo`). The first
  // use simulates it (about a minute); a progress dialog shows it and can cancel it.
  QProgressDialog dialog(QCoreApplication::translate("demo", "Simulating the demo mission..."),
                         QCoreApplication::translate("demo", "Cancel"), 0, 1000);
  dialog.setWindowTitle(QCoreApplication::translate("demo", "Waterline demo"));
  dialog.setMinimumDuration(300);
  Progress progress;
  const auto cancel = progress.cancelFlag();
  QObject::connect(&dialog, &QProgressDialog::canceled, [cancel] { cancel->store(true); });
  progress.setCallback([&dialog](const std::string&, double fraction, const std::string&) {
    if (fraction >= 0) dialog.setValue(static_cast<int>(fraction * 1000));
    QCoreApplication::processEvents();
  });
  return demo::ensureMission(progress);
}

}  // namespace wl::gui
