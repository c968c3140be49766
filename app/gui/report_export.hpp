#pragma once
// File > Export Report...: the PDF inspection report of the result the window shows, the
// same pages as `waterline-cli report` (app/report). The action (object name
// exportReportAction) is enabled while a result is shown; it asks for the file with a
// QFileDialog (tests answer it) and writes the report in the background behind a
// window-modal progress dialog (reportProgressDialog) whose Cancel stops it within a
// second and leaves no file; the status bar says what it wrote, a message box
// (reportErrorBox) why it could not. report_export.cpp says which part runs where.
#include <QObject>
#include <QString>
#include <atomic>
#include <filesystem>
#include <memory>

class QAction;
class QMenu;
class QProgressDialog;
class QThread;

namespace wl::report {
struct ReportInput;
struct RenderedViews;
}  // namespace wl::report

namespace wl::gui {

class MainWindow;

class ReportExport : public QObject {
  Q_OBJECT
 public:
  // Adds the action to menu; window must outlive this object (its parent).
  ReportExport(MainWindow* window, QMenu* menu);
  ~ReportExport() override;  // cancels a running report and waits for its worker

  // Starts writing the report of the shown result to pdf; false with *error when nothing
  // is shown or a report is being written. reportEnded tells the end.
  bool start(const std::filesystem::path& pdf, QString* error = nullptr);
  void cancel();
  bool isRunning() const { return running_; }
  // Why the last report failed (empty after a success or a cancel).
  const QString& lastError() const { return last_error_; }
  QAction* action() const { return action_; }

 signals:
  // The report was written (ok), failed or was cancelled (!ok).
  void reportEnded(bool ok);

 private:
  void exportFromDialog();
  void renderThenWrite(std::shared_ptr<const report::ReportInput> in);
  void finish(bool ok, bool cancelled, const QString& message);
  void runOnWorker(std::function<void()> work);  // one worker at a time, joined in finish
  void setStep(int value, const QString& label);

  MainWindow* window_;
  QAction* action_;
  QProgressDialog* dialog_ = nullptr;
  QThread* thread_ = nullptr;
  std::shared_ptr<std::atomic<bool>> cancelled_;
  std::filesystem::path pdf_;
  bool running_ = false;
  QString last_error_;
};

}  // namespace wl::gui
