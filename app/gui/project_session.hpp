#pragma once
// The window's project file (docs/formats.md "Project file"): File > New Project, Open
// Project, Open Recent, Save, Save As; the title with the file name and its modified
// state; the question before unsaved changes are dropped (Save / Discard / Cancel); and
// crash safety: an autosave to a sidecar file every few minutes (QSettings
// "autosave/intervalMinutes", default 3) and after each finished reconstruction, a
// session marker (SessionLock) that a clean exit removes, and the autosave of a session
// that did not exit cleanly offered back at the next start.
//
// Saved: the document's input and view (with the viewport's camera), the parameter
// panel's values, the result folder the Reconstruct dock writes to, the measurements
// (MeasurementModel), and the parts of the project the window does not edit (mode,
// extrinsic history). Saving is
// atomic (core/project writes through core/io/atomic_file).
#include <QObject>
#include <QString>
#include <QStringList>
#include <filesystem>
#include <memory>

#include "app/gui/session_lock.hpp"
#include "core/project/project_file.hpp"

class QAction;
class QMenu;
class QTimer;

namespace wl::gui {

class MainWindow;

class ProjectSession : public QObject {
  Q_OBJECT
 public:
  explicit ProjectSession(MainWindow* window);
  ~ProjectSession() override;

  // Adds New Project, Open Project, Open Recent, Save and Save As to the File menu.
  void addFileActions(QMenu* file);

  // Opens a project file: its input, parameters, view, camera and result folder (shown in
  // the Layers dock when it holds results). False with *error (naming the file) when it
  // is refused; the window keeps what it showed. Asks nothing.
  bool openProject(const std::filesystem::path& file, QString* error = nullptr);
  // Writes the project to file (atomically), makes it the project file and clean.
  bool saveTo(const std::filesystem::path& file, QString* error = nullptr);
  // Save: to the project file, or Save As when untitled. False when nothing was saved.
  bool save();
  bool saveAs();
  // Unsaved changes: asks Save / Discard / Cancel; true when the caller may go on.
  bool maybeSave();

  // The project as the window has it now.
  Project currentProject() const;
  // Where the autosave goes: FILE.wlproj.autosave beside the project file, or
  // SessionLock::folder()/untitled-<pid>.wlproj.autosave.
  std::filesystem::path autosaveFile() const;
  // Writes the autosave now when there is something to lose (an input, and changes or
  // no project file); returns whether it wrote.
  bool autosave();
  // After a crash: asks whether to restore the newest autosave a stale session left
  // (Restore / Discard); restores it as the modified project it was. Returns whether it did.
  bool offerRecovery();
  // Clean exit: removes the autosave and the session marker.
  void endSession();

  QStringList recentProjects() const;

 private:
  void newFromDialog();
  void openFromDialog();
  void openRecent(const QString& file);
  bool applyProject(const Project& p, const std::filesystem::path& file, QString* error);
  void addRecent(const std::filesystem::path& file);
  void rebuildRecentMenu();
  void updateTitle();
  void syncActions();
  void removeAutosave();

  MainWindow* w_;
  QTimer* timer_;
  SessionLock lock_;
  QMenu* recent_menu_ = nullptr;
  QAction* save_ = nullptr;
  QAction* save_as_ = nullptr;
  std::filesystem::path last_autosave_;  // the file the last autosave wrote
};

}  // namespace wl::gui
