#pragma once
// File > Export Report...: the PDF inspection report of the result the window shows, the
// same pages as `waterline-cli report` (app/report). The action (object name
// exportReportAction) is enabled while a result is shown; it asks for the file with a
// QFileDialog (tests answer it), writes the report with the wait cursor on and says in
// the status bar what it wrote, or in a message box (reportErrorBox) why it could not.
#include <QObject>
#include <QString>
#include <filesystem>

class QAction;
class QMenu;

namespace wl::gui {

class MainWindow;

class ReportExport : public QObject {
  Q_OBJECT
 public:
  // Adds the action to menu; window must outlive this object (its parent).
  ReportExport(MainWindow* window, QMenu* menu);

  // Writes the report of the shown result to pdf. Empty on success, else why not.
  QString exportTo(const std::filesystem::path& pdf);
  QAction* action() const { return action_; }

 private:
  void exportFromDialog();
  MainWindow* window_;
  QAction* action_;
};

}  // namespace wl::gui
