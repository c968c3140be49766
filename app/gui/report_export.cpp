#include "app/gui/report_export.hpp"

#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>

#include "app/gui/main_window.hpp"
#include "app/gui/project_document.hpp"
#include "app/gui/reconstruction_layers.hpp"
#include "app/report/report_writer.hpp"
#include "core/common/version.hpp"
#include "core/io/read_cloud.hpp"
#include "core/project/project_file.hpp"

namespace fs = std::filesystem;

namespace wl::gui {
namespace {

QString qs(const fs::path& p) { return QString::fromStdString(p.string()); }

}  // namespace

ReportExport::ReportExport(MainWindow* window, QMenu* menu)
    : QObject(window), window_(window), action_(menu->addAction(tr("Export &Report..."))) {
  setObjectName(QStringLiteral("reportExport"));
  action_->setObjectName(QStringLiteral("exportReportAction"));
  action_->setStatusTip(tr("Write the PDF inspection report of the result shown"));
  action_->setEnabled(false);
  connect(action_, &QAction::triggered, this, &ReportExport::exportFromDialog);
  ReconstructionLayers* layers = window->reconstructionLayers();
  connect(layers, &ReconstructionLayers::shown, this,
          [this, layers] { action_->setEnabled(layers->result() != nullptr); });
}

QString ReportExport::exportTo(const fs::path& pdf) {
  const auto& result = window_->reconstructionLayers()->result();
  if (!result) return tr("No reconstruction result is shown.");
  // The project's file when it is the one whose result is shown: the report adds the
  // history of the sonar extrinsics it holds.
  fs::path input = result->out_dir;
  const fs::path project = window_->document()->projectFile();
  try {
    if (!project.empty() && fs::exists(project) &&
        fs::equivalent(readProjectFile(project).result_dir, result->out_dir))
      input = project;
  } catch (const std::exception&) {
    // an unreadable or moved project: the result folder alone
  }
  QApplication::setOverrideCursor(Qt::WaitCursor);
  QString error;
  try {
    report::ReportOptions options;
    options.generator = QStringLiteral("waterline %1").arg(QLatin1String(kVersion));
    const report::ReportSummary s = report::writeReport(input, pdf, options);
    QString msg = tr("Report written: %1 (%n page(s))", nullptr, s.pages).arg(qs(pdf));
    if (!s.views_note.isEmpty()) msg += tr("; no model views: %1").arg(s.views_note);
    window_->statusBar()->showMessage(msg);
  } catch (const std::exception& e) {
    error = QString::fromStdString(e.what());
  }
  QApplication::restoreOverrideCursor();
  return error;
}

void ReportExport::exportFromDialog() {
  const auto& result = window_->reconstructionLayers()->result();
  if (!result) return;
  QSettings settings;
  QString folder = settings.value(QStringLiteral("paths/lastReportFolder")).toString();
  if (folder.isEmpty()) folder = qs(result->out_dir.parent_path());
  const QString start =
      folder + QLatin1Char('/') + qs(result->out_dir.filename()) + QStringLiteral("-report.pdf");
  const QString chosen =
      QFileDialog::getSaveFileName(window_, tr("Export Report"), start, tr("PDF files (*.pdf)"));
  if (chosen.isEmpty()) return;
  fs::path file = chosen.toStdString();
  if (lowercaseExtension(file) != ".pdf") file += ".pdf";
  settings.setValue(QStringLiteral("paths/lastReportFolder"), qs(file.parent_path()));
  const QString error = exportTo(file);
  if (error.isEmpty()) return;
  QMessageBox box(QMessageBox::Warning, tr("Cannot export the report"),
                  tr("Cannot write %1:\n%2").arg(qs(file), error), QMessageBox::Ok, window_);
  box.setObjectName(QStringLiteral("reportErrorBox"));
  box.exec();
}

}  // namespace wl::gui
