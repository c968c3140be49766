#include "app/gui/project_session.hpp"

#include <unistd.h>

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>
#include <algorithm>

#include "app/gui/main_window.hpp"
#include "app/gui/measurements.hpp"
#include "app/gui/project_document.hpp"
#include "app/gui/project_view.hpp"
#include "app/gui/reconstruct_panel.hpp"
#include "core/pipeline/pipeline.hpp"
#include "widgets/parameter_panel.hpp"
#include "widgets/viewport.hpp"

namespace wl::gui {
namespace {

namespace fs = std::filesystem;

constexpr int kRecentMax = 8;
const QString kRecentKey = QStringLiteral("project/recent");
const QString kIntervalKey = QStringLiteral("autosave/intervalMinutes");

QString qs(const fs::path& p) { return QString::fromStdString(p.string()); }

fs::path withExtension(fs::path file) {
  if (file.extension() != kProjectExtension) file += kProjectExtension;
  return file;
}

}  // namespace

ProjectSession::ProjectSession(MainWindow* window) : QObject(window), w_(window) {
  setObjectName(QStringLiteral("projectSession"));
  timer_ = new QTimer(this);
  timer_->setObjectName(QStringLiteral("autosaveTimer"));
  const double minutes = QSettings().value(kIntervalKey, 3.0).toDouble();
  timer_->setInterval(static_cast<int>(std::max(minutes, 0.0005) * 60000.0));
  connect(timer_, &QTimer::timeout, this, [this] { autosave(); });
  timer_->start();
  ProjectDocument* doc = w_->document();
  connect(doc, &ProjectDocument::modifiedChanged, this, [this] { updateTitle(); });
  connect(doc, &ProjectDocument::projectFileChanged, this, [this] {
    updateTitle();
    lock_.update(w_->document()->projectFile(), autosaveFile());
  });
  connect(doc, &ProjectDocument::inputChanged, this, [this] {
    updateTitle();
    syncActions();
    lock_.update(w_->document()->projectFile(), autosaveFile());
  });
  // A finished job is minutes of work whose parameters should survive a crash.
  connect(w_->reconstructPanel(), &ReconstructPanel::resultReady, this, [this] { autosave(); });
}

ProjectSession::~ProjectSession() = default;

void ProjectSession::addFileActions(QMenu* file) {
  QAction* create = file->addAction(tr("&New Project from Mission or Scan Folder..."), this,
                                    &ProjectSession::newFromDialog);
  create->setObjectName(QStringLiteral("newProjectAction"));
  create->setShortcut(QKeySequence::New);
  QAction* open = file->addAction(tr("&Open Project..."), this, &ProjectSession::openFromDialog);
  open->setObjectName(QStringLiteral("openProjectAction"));
  open->setShortcut(QKeySequence::Open);
  recent_menu_ = file->addMenu(tr("Open &Recent"));
  recent_menu_->setObjectName(QStringLiteral("openRecentMenu"));
  connect(recent_menu_, &QMenu::aboutToShow, this, &ProjectSession::rebuildRecentMenu);
  rebuildRecentMenu();
  file->addSeparator();
  save_ = file->addAction(tr("&Save Project"), this, [this] { save(); });
  save_->setObjectName(QStringLiteral("saveProjectAction"));
  save_->setShortcut(QKeySequence::Save);
  save_as_ = file->addAction(tr("Save Project &As..."), this, [this] { saveAs(); });
  save_as_->setObjectName(QStringLiteral("saveProjectAsAction"));
  save_as_->setShortcut(QKeySequence::SaveAs);
  syncActions();
}

void ProjectSession::syncActions() {
  const bool input = w_->document()->hasInput();
  if (save_) save_->setEnabled(input);
  if (save_as_) save_as_->setEnabled(input);
}

void ProjectSession::updateTitle() {
  const ProjectDocument* doc = w_->document();
  QString name;
  if (!doc->projectFile().empty()) {
    name = qs(doc->projectFile().filename());
  } else if (doc->hasInput()) {
    const fs::path& in = doc->inputPath();
    name = tr("%1 (unsaved project)")
               .arg(qs(in.filename().empty() ? in.parent_path().filename() : in.filename()));
  }
  w_->setWindowTitle(name.isEmpty() ? tr("Waterline[*]") : tr("%1[*] - Waterline").arg(name));
  w_->setWindowModified(doc->isModified());
}

Project ProjectSession::currentProject() const {
  const ProjectDocument* doc = w_->document();
  Project p = doc->project();
  p.input = fs::absolute(doc->inputPath()).lexically_normal();
  // Extrinsics never edited stay the mission's (the pipeline's rule, effectiveParameters).
  p.parameters = ParameterSet::fromJson(
      effectiveParameters(w_->reconstructPanel()->parameterPanel()->parameters(), doc->sequence())
          .toJson(),
      "project");
  recordExtrinsics(p, "hand", utcNowIso8601());
  p.mode = w_->reconstructPanel()->mode();
  p.result_dir = w_->reconstructPanel()->outputDir();
  p.views.front() = projectViewOf(doc->view(), cameraOf(*w_->viewport()));
  p.measurements = doc->measurements()->toJson();
  return p;
}

bool ProjectSession::saveTo(const fs::path& file_in, QString* error) {
  ProjectDocument* doc = w_->document();
  if (!doc->hasInput()) {
    if (error) *error = tr("nothing to save: open a mission or scan folder first");
    return false;
  }
  const fs::path file = fs::absolute(file_in).lexically_normal();
  try {
    const Project p = currentProject();
    writeProjectFile(file, p);
    doc->project() = p;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  removeAutosave();  // the saved file is newer than any autosave
  doc->setProjectFile(file);
  doc->markSaved();
  addRecent(file);
  updateTitle();
  w_->statusBar()->showMessage(tr("Saved %1").arg(qs(file)), 5000);
  return true;
}

bool ProjectSession::save() {
  const fs::path& file = w_->document()->projectFile();
  if (file.empty()) return saveAs();
  QString error;
  if (saveTo(file, &error)) return true;
  QMessageBox::warning(w_, tr("Cannot save"), tr("Cannot save %1:\n%2").arg(qs(file), error));
  return false;
}

bool ProjectSession::saveAs() {
  if (!w_->document()->hasInput()) return false;
  QString start = qs(w_->document()->projectFile());
  if (start.isEmpty())
    start = QSettings().value(QStringLiteral("paths/lastProjectFolder")).toString();
  const QString chosen = QFileDialog::getSaveFileName(w_, tr("Save Project As"), start,
                                                      tr("Waterline projects (*.wlproj)"));
  if (chosen.isEmpty()) return false;
  const fs::path file = withExtension(chosen.toStdString());
  QSettings().setValue(QStringLiteral("paths/lastProjectFolder"), qs(file.parent_path()));
  QString error;
  if (saveTo(file, &error)) return true;
  QMessageBox::warning(w_, tr("Cannot save"), tr("Cannot save %1:\n%2").arg(qs(file), error));
  return false;
}

bool ProjectSession::maybeSave() {
  if (!w_->document()->isModified()) return true;
  QMessageBox box(QMessageBox::Warning, tr("Unsaved changes"),
                  tr("The project has unsaved changes. Save them?"),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, w_);
  box.setObjectName(QStringLiteral("unsavedChangesBox"));
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec()) {
    case QMessageBox::Save:
      return save();
    case QMessageBox::Discard:
      return true;
    default:
      return false;
  }
}

bool ProjectSession::applyProject(const Project& p, const fs::path& file, QString* error) {
  if (!w_->openProjectInput(p, file, error)) return false;
  ReconstructPanel* panel = w_->reconstructPanel();
  panel->parameterPanel()->setParameters(p.parameters);
  panel->setMode(p.mode);
  panel->setOutputDir(p.result_dir);
  std::error_code ec;
  if (!p.result_dir.empty() && fs::exists(p.result_dir / "report.json", ec))
    w_->openResult(p.result_dir);  // a result that cannot be read leaves the scans shown
  if (p.views.front().camera) applyCamera(*w_->viewport(), *p.views.front().camera);
  w_->document()->markSaved();  // the parameters above went in without undo steps
  updateTitle();
  return true;
}

bool ProjectSession::openProject(const fs::path& file_in, QString* error) {
  const fs::path file = fs::absolute(file_in).lexically_normal();
  Project p;
  try {
    p = readProjectFile(file);
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    w_->statusBar()->showMessage(tr("Cannot open %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  if (!applyProject(p, file, error)) return false;
  if (p.file_version < kProjectVersion) {
    w_->document()->markModified();  // migrated: saving writes this build's version
    w_->statusBar()->showMessage(tr("%1 is a version %2 project: it will be saved as version %3")
                                     .arg(qs(file.filename()))
                                     .arg(p.file_version)
                                     .arg(kProjectVersion),
                                 10000);
  }
  addRecent(file);
  return true;
}

void ProjectSession::newFromDialog() {
  if (!maybeSave()) return;
  const QString start = QSettings().value(QStringLiteral("paths/lastInput")).toString();
  const QString dir =
      QFileDialog::getExistingDirectory(w_, tr("New Project from Mission or Scan Folder"), start);
  if (dir.isEmpty()) return;
  QString error;
  if (!w_->openInput(dir.toStdString(), &error))
    QMessageBox::warning(w_, tr("Cannot open"), tr("Cannot open %1:\n%2").arg(dir, error));
}

void ProjectSession::openFromDialog() {
  if (!maybeSave()) return;
  const QString start = QSettings().value(QStringLiteral("paths/lastProjectFolder")).toString();
  const QString file = QFileDialog::getOpenFileName(w_, tr("Open Project"), start,
                                                    tr("Waterline projects (*.wlproj)"));
  if (file.isEmpty()) return;
  QSettings().setValue(QStringLiteral("paths/lastProjectFolder"), QFileInfo(file).absolutePath());
  QString error;
  if (!openProject(file.toStdString(), &error))
    QMessageBox::warning(w_, tr("Cannot open"), tr("Cannot open %1:\n%2").arg(file, error));
}

void ProjectSession::openRecent(const QString& file) {
  if (!maybeSave()) return;
  QString error;
  if (!openProject(file.toStdString(), &error))
    QMessageBox::warning(w_, tr("Cannot open"), tr("Cannot open %1:\n%2").arg(file, error));
}

QStringList ProjectSession::recentProjects() const {
  return QSettings().value(kRecentKey).toStringList();
}

void ProjectSession::addRecent(const fs::path& file) {
  QStringList list = recentProjects();
  list.removeAll(qs(file));
  list.prepend(qs(file));
  while (list.size() > kRecentMax) list.removeLast();
  QSettings().setValue(kRecentKey, list);
  rebuildRecentMenu();
}

void ProjectSession::rebuildRecentMenu() {
  if (!recent_menu_) return;
  recent_menu_->clear();
  const QStringList list = recentProjects();
  for (int i = 0; i < list.size(); ++i) {
    const QString file = list[i];
    QAction* a = recent_menu_->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(file), this,
                                         [this, file] { openRecent(file); });
    a->setObjectName(QStringLiteral("recentProject%1").arg(i + 1));
    a->setData(file);
  }
  if (list.isEmpty()) {
    recent_menu_->addAction(tr("(no recent projects)"))->setEnabled(false);
    return;
  }
  recent_menu_->addSeparator();
  recent_menu_->addAction(tr("&Clear List"), this, [this] {
    QSettings().remove(kRecentKey);
    rebuildRecentMenu();
  });
}

fs::path ProjectSession::autosaveFile() const {
  const fs::path& file = w_->document()->projectFile();
  if (!file.empty()) return fs::path(file.string() + ".autosave");
  return SessionLock::folder() /
         ("untitled-" + std::to_string(::getpid()) + kProjectExtension + ".autosave");
}

bool ProjectSession::autosave() {
  const ProjectDocument* doc = w_->document();
  if (!doc->hasInput() || (!doc->isModified() && !doc->projectFile().empty())) return false;
  const fs::path target = autosaveFile();
  try {
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
    // Paths relative to the autosave's folder: beside the project file, they resolve as
    // the project's own.
    writeProjectFile(target, currentProject());
  } catch (const std::exception& e) {
    w_->statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromStdString(e.what())),
                                 10000);
    return false;
  }
  if (last_autosave_ != target) {
    std::error_code ec;
    if (!last_autosave_.empty()) fs::remove(last_autosave_, ec);
    last_autosave_ = target;
  }
  lock_.update(doc->projectFile(), target);
  return true;
}

void ProjectSession::removeAutosave() {
  std::error_code ec;
  if (!last_autosave_.empty()) fs::remove(last_autosave_, ec);
  last_autosave_.clear();
}

bool ProjectSession::offerRecovery() {
  std::vector<StaleSession> stale = SessionLock::stale();
  std::error_code ec;
  // Markers whose session wrote no autosave lost nothing: drop them.
  std::vector<StaleSession> with_autosave;
  for (const auto& s : stale) {
    if (!s.autosave.empty() && fs::exists(s.autosave, ec))
      with_autosave.push_back(s);
    else
      fs::remove(s.lock_file, ec);
  }
  if (with_autosave.empty()) return false;
  const StaleSession s = with_autosave.back();  // the newest
  for (std::size_t i = 0; i + 1 < with_autosave.size(); ++i) {
    fs::remove(with_autosave[i].autosave, ec);  // older crashes: the newest supersedes them
    fs::remove(with_autosave[i].lock_file, ec);
  }
  QMessageBox box(QMessageBox::Question, tr("Restore autosaved project?"),
                  tr("Waterline did not exit cleanly last time. Restore the autosaved state of "
                     "%1?")
                      .arg(s.project.empty() ? tr("the unsaved project") : qs(s.project)),
                  QMessageBox::NoButton, w_);
  box.setObjectName(QStringLiteral("recoverAutosaveBox"));
  QPushButton* restore = box.addButton(tr("Restore"), QMessageBox::AcceptRole);
  restore->setObjectName(QStringLiteral("restoreButton"));
  box.addButton(QMessageBox::Discard)->setObjectName(QStringLiteral("discardButton"));
  box.setDefaultButton(restore);
  box.exec();
  bool restored = false;
  if (box.clickedButton() == restore) {
    QString error;
    try {
      const Project p = readProjectFile(s.autosave);
      restored = applyProject(p, s.project, &error);
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    if (restored) {
      w_->document()->markModified();  // not saved yet
      autosave();                      // this session's own autosave holds it from now on
    } else {
      QMessageBox::warning(w_, tr("Cannot restore"),
                           tr("Cannot restore the autosave:\n%1").arg(error));
    }
  }
  if (s.autosave != last_autosave_) fs::remove(s.autosave, ec);
  fs::remove(s.lock_file, ec);
  return restored;
}

void ProjectSession::endSession() {
  removeAutosave();
  lock_.release();
  timer_->stop();
}

}  // namespace wl::gui
