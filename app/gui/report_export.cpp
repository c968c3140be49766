#include "app/gui/report_export.hpp"

#include <QAction>
#include <QCoreApplication>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSettings>
#include <QStatusBar>
#include <QThread>

#include "app/gui/main_window.hpp"
#include "app/gui/project_document.hpp"
#include "app/gui/reconstruction_layers.hpp"
#include "app/report/report_writer.hpp"
#include "core/common/error.hpp"
#include "core/common/version.hpp"
#include "core/io/read_cloud.hpp"
#include "core/project/project_file.hpp"

namespace fs = std::filesystem;

// Which part of the report runs where. Reading the inputs and laying out and writing the
// PDF (QPdfWriter + QPainter, which Qt allows on any thread) run on a worker thread. The
// model views do not: they are VTK renders, and VTK's rendering is not thread-safe
// against the window's own viewport, which renders on the GUI thread at any moment (the
// OpenGL function loader, shader and texture caches and text renderer are process-wide
// singletons in VTK 9), and Debian's VTK draws them through Xlib/GLX, whose use from two
// threads needs XInitThreads before the first Xlib call, which Qt's xcb platform does
// not promise. So the views render on the GUI thread, one at a time with the events
// processed between them (the progress dialog's Cancel, repaints): the longest pause is
// one view (0.1 to 0.7 s at 2400 x 1500 under Mesa on the shared 2-core test machine,
// the occupancy grid's the longest), and reading the inputs and compressing the pictures
// into the PDF are the worker's.

namespace wl::gui {
namespace {

QString qs(const fs::path& p) { return QString::fromStdString(p.string()); }

// The dialog's bar: 0-10 reading, 10-50 the views, 50-100 the pages and the file.
constexpr int kReadDone = 10, kViewsDone = 50, kAllDone = 100;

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
          [this, layers] { action_->setEnabled(layers->result() != nullptr && !running_); });
}

ReportExport::~ReportExport() {
  if (cancelled_) cancelled_->store(true);
  if (thread_) {
    thread_->wait();
    delete thread_;
  }
}

void ReportExport::runOnWorker(std::function<void()> work) {
  thread_ = QThread::create(std::move(work));
  thread_->setObjectName(QStringLiteral("reportExport"));
  thread_->start();
}

void ReportExport::setStep(int value, const QString& label) {
  if (!dialog_) return;
  dialog_->setValue(value);
  dialog_->setLabelText(label);
}

bool ReportExport::start(const fs::path& pdf, QString* error) {
  const auto& result = window_->reconstructionLayers()->result();
  if (!result || running_) {
    if (error)
      *error = result ? tr("A report is being written.") : tr("No reconstruction result is shown.");
    return false;
  }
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
  pdf_ = pdf;
  last_error_.clear();
  running_ = true;
  action_->setEnabled(false);
  cancelled_ = std::make_shared<std::atomic<bool>>(false);
  dialog_ = new QProgressDialog(tr("Reading the result..."), tr("Cancel"), 0, kAllDone, window_);
  dialog_->setObjectName(QStringLiteral("reportProgressDialog"));
  dialog_->setWindowTitle(tr("Export Report"));
  dialog_->setWindowModality(Qt::WindowModal);
  dialog_->setMinimumDuration(0);
  dialog_->setAutoClose(false);
  dialog_->setAutoReset(false);
  connect(dialog_, &QProgressDialog::canceled, this, &ReportExport::cancel);
  dialog_->setValue(0);
  dialog_->show();
  window_->statusBar()->showMessage(tr("Writing the report %1...").arg(qs(pdf)));

  runOnWorker([this, input, cancelled = cancelled_] {
    std::shared_ptr<const report::ReportInput> in;
    QString message;
    try {
      in = std::make_shared<const report::ReportInput>(report::loadReportInput(input));
    } catch (const std::exception& e) {
      message = QString::fromStdString(e.what());
    }
    QMetaObject::invokeMethod(
        this,
        [this, in, message, cancelled] {
          thread_->wait();
          delete thread_;
          thread_ = nullptr;
          if (!in)
            finish(false, false, message);
          else if (cancelled->load())
            finish(false, true, {});
          else
            renderThenWrite(in);
        },
        Qt::QueuedConnection);
  });
  return true;
}

void ReportExport::renderThenWrite(std::shared_ptr<const report::ReportInput> in) {
  report::ReportOptions options;
  options.generator = QStringLiteral("waterline %1").arg(QLatin1String(kVersion));
  setStep(kReadDone, tr("Rendering the model views..."));
  auto views = std::make_shared<report::RenderedViews>();
  try {
    // On the GUI thread (see the top of this file); between views the events run, so a
    // click on Cancel lands and stops here.
    *views = report::renderViews(*in, options, [this](int done, int total) {
      setStep(kReadDone + (kViewsDone - kReadDone) * done / std::max(total, 1),
              tr("Rendering the model views (%1 of %2)...").arg(done).arg(total));
      QCoreApplication::processEvents();
      if (cancelled_->load()) throw CancelledError();
    });
  } catch (const CancelledError&) {
    finish(false, true, {});
    return;
  } catch (const std::exception& e) {
    finish(false, false, QString::fromStdString(e.what()));
    return;
  }
  setStep(kViewsDone, tr("Writing the pages..."));
  runOnWorker([this, in, views, options, pdf = pdf_, cancelled = cancelled_] {
    bool ok = false, was_cancelled = false;
    QString message;
    try {
      const report::ReportSummary s =
          report::writeReportPdf(*in, *views, pdf, options, [&](int done, int total) {
            if (cancelled->load()) throw CancelledError();
            const int value = kViewsDone + (kAllDone - kViewsDone) * done / (total + 1);
            QMetaObject::invokeMethod(
                this, [this, value] { setStep(value, tr("Writing the pages...")); },
                Qt::QueuedConnection);
          });
      ok = true;
      message = tr("Report written: %1 (%n page(s))", nullptr, s.pages).arg(qs(pdf));
      if (!s.views_note.isEmpty()) message += tr("; no model views: %1").arg(s.views_note);
    } catch (const CancelledError&) {
      was_cancelled = true;
    } catch (const std::exception& e) {
      message = QString::fromStdString(e.what());
    }
    QMetaObject::invokeMethod(
        this,
        [this, ok, was_cancelled, message] {
          thread_->wait();
          delete thread_;
          thread_ = nullptr;
          // A cancel that came after the file was written: the file stands, and says so.
          finish(ok, was_cancelled, message);
        },
        Qt::QueuedConnection);
  });
}

void ReportExport::cancel() {
  if (cancelled_) cancelled_->store(true);
  if (dialog_) dialog_->setLabelText(tr("Cancelling..."));
}

void ReportExport::finish(bool ok, bool cancelled, const QString& message) {
  running_ = false;
  if (dialog_) {
    dialog_->hide();
    dialog_->deleteLater();
    dialog_ = nullptr;
  }
  action_->setEnabled(window_->reconstructionLayers()->result() != nullptr);
  if (ok) {
    window_->statusBar()->showMessage(message);
  } else if (cancelled) {
    window_->statusBar()->showMessage(tr("Report cancelled: %1 was not written").arg(qs(pdf_)));
  } else {
    last_error_ = message;
    window_->statusBar()->clearMessage();
    emit reportEnded(false);
    QMessageBox box(QMessageBox::Warning, tr("Cannot export the report"),
                    tr("Cannot write %1:\n%2").arg(qs(pdf_), message), QMessageBox::Ok, window_);
    box.setObjectName(QStringLiteral("reportErrorBox"));
    box.exec();
    return;
  }
  emit reportEnded(ok);
}

void ReportExport::exportFromDialog() {
  const auto& result = window_->reconstructionLayers()->result();
  if (!result || running_) return;
  QSettings settings;
  QString folder = settings.value(QStringLiteral("paths/lastReportFolder")).toString();
  if (folder.isEmpty()) folder = qs(result->out_dir.parent_path());
  const QString start_name =
      folder + QLatin1Char('/') + qs(result->out_dir.filename()) + QStringLiteral("-report.pdf");
  const QString chosen = QFileDialog::getSaveFileName(window_, tr("Export Report"), start_name,
                                                      tr("PDF files (*.pdf)"));
  if (chosen.isEmpty()) return;
  fs::path file = chosen.toStdString();
  if (lowercaseExtension(file) != ".pdf") file += ".pdf";
  settings.setValue(QStringLiteral("paths/lastReportFolder"), qs(file.parent_path()));
  pdf_ = file;
  QString error;
  if (!start(file, &error)) finish(false, false, error);
}

}  // namespace wl::gui
