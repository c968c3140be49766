#pragma once
// File > Export: the outputs of the result the window shows, in the formats the tools
// downstream open (docs/user-guide.md "Exporting"): Mesh... (PLY, OBJ + MTL, STL),
// Cloud... (the dense or the map cloud as PLY, PCD, LAS), Occupancy Grid... (the OctoMap
// tree, .bt) and Trajectory... (TUM, CSV). The writing is core/export's exportResult, the
// same as `waterline-cli export`, so the files are the same bytes. Each entry is enabled
// only while the shown result holds its output (its tooltip says why not otherwise); the
// format comes from the chosen file's extension, else from the dialog's filter. The
// export runs on a worker thread with a progress bar and a Cancel button in the status
// bar; a cancelled or failed export leaves no file, a failure is shown in a message box
// (exportErrorBox) naming the file and the reason. Screenshot of the View...
// (view_screenshot.hpp) saves the 3-D view as a PNG at a chosen size.
#include <QObject>
#include <QString>
#include <filesystem>
#include <memory>
#include <string>

class QAction;
class QMenu;
class QProgressBar;
class QThread;
class QToolButton;

namespace wl {
class Progress;
}

namespace wl::gui {

class MainWindow;

class ResultExportMenu : public QObject {
  Q_OBJECT
 public:
  // Adds the Export submenu to menu; window must outlive this object (its parent).
  ResultExportMenu(MainWindow* window, QMenu* menu);
  ~ResultExportMenu() override;  // cancels a running export and waits for it

  // Starts exporting `what` (core/export's kinds) of the shown result to file in the
  // background; false with *error when nothing is shown or an export is running.
  bool startExport(const std::string& what, const std::filesystem::path& file,
                   QString* error = nullptr);
  void cancel();
  bool isRunning() const { return thread_ != nullptr; }
  // Why the last export failed (empty after a success or a cancel).
  const QString& lastError() const { return last_error_; }

 signals:
  // An export ended: written (ok), failed or cancelled (!ok).
  void exportEnded(bool ok);

 private:
  void updateActions();
  void exportFromDialog(const std::string& kind);
  void finish(bool ok, bool cancelled, const QString& message);

  MainWindow* window_;
  QMenu* menu_;
  QAction* mesh_;
  QAction* cloud_;
  QAction* occupancy_;
  QAction* trajectory_;
  QProgressBar* bar_;
  QToolButton* cancel_button_;
  QThread* thread_ = nullptr;
  std::shared_ptr<Progress> progress_;
  std::filesystem::path file_;  // the running export's file
  QString last_error_;
};

}  // namespace wl::gui
