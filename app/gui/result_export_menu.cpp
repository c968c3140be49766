#include "app/gui/result_export_menu.hpp"

#include <QAction>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QProgressBar>
#include <QSettings>
#include <QStatusBar>
#include <QThread>
#include <QToolButton>

#include "app/gui/main_window.hpp"
#include "app/gui/reconstruction_layers.hpp"
#include "app/gui/reconstruction_result.hpp"
#include "app/gui/view_screenshot.hpp"
#include "core/common/error.hpp"
#include "core/common/progress.hpp"
#include "core/common/version.hpp"
#include "core/export/result_export.hpp"
#include "core/io/read_cloud.hpp"

namespace fs = std::filesystem;

namespace wl::gui {
namespace {

QString qs(const fs::path& p) { return QString::fromStdString(p.string()); }

// One choice of a save dialog: its filter text, the output it exports and the extension.
struct Choice {
  QString filter;
  std::string what;
  std::string ext;
};

std::vector<Choice> choices(const std::string& kind, const fs::path& dir) {
  if (kind == "mesh")
    return {{ResultExportMenu::tr("PLY mesh (*.ply)"), "mesh", ".ply"},
            {ResultExportMenu::tr("OBJ mesh with materials (*.obj)"), "mesh", ".obj"},
            {ResultExportMenu::tr("STL mesh, binary (*.stl)"), "mesh", ".stl"}};
  if (kind == "occupancy")
    return {{ResultExportMenu::tr("OctoMap tree (*.bt)"), "occupancy", ".bt"}};
  if (kind == "trajectory")
    return {{ResultExportMenu::tr("TUM trajectory (*.tum)"), "trajectory", ".tum"},
            {ResultExportMenu::tr("CSV trajectory (*.csv)"), "trajectory", ".csv"}};
  std::vector<Choice> c;  // clouds: the dense cloud first, then the map, as far as present
  if (fs::is_regular_file(dir / "dense.ply"))
    for (const auto& [f, e] : {std::pair{ResultExportMenu::tr("Dense cloud, PLY (*.ply)"), ".ply"},
                               {ResultExportMenu::tr("Dense cloud, PCD (*.pcd)"), ".pcd"},
                               {ResultExportMenu::tr("Dense cloud, LAS 1.4 (*.las)"), ".las"}})
      c.push_back({f, "dense", e});
  if (fs::is_regular_file(dir / "map.ply"))
    for (const auto& [f, e] : {std::pair{ResultExportMenu::tr("Map cloud, PLY (*.ply)"), ".ply"},
                               {ResultExportMenu::tr("Map cloud, PCD (*.pcd)"), ".pcd"},
                               {ResultExportMenu::tr("Map cloud, LAS 1.4 (*.las)"), ".las"}})
      c.push_back({f, "map", e});
  return c;
}

}  // namespace

ResultExportMenu::ResultExportMenu(MainWindow* window, QMenu* menu)
    : QObject(window), window_(window), menu_(menu->addMenu(tr("&Export"))) {
  setObjectName(QStringLiteral("resultExport"));
  menu_->setObjectName(QStringLiteral("exportMenu"));
  menu_->setToolTipsVisible(true);  // the disabled entries say why
  auto add = [this](const QString& text, const char* name, const std::string& kind) {
    QAction* a = menu_->addAction(text);
    a->setObjectName(QLatin1String(name));
    connect(a, &QAction::triggered, this, [this, kind] { exportFromDialog(kind); });
    return a;
  };
  mesh_ = add(tr("&Mesh..."), "exportMeshAction", "mesh");
  cloud_ = add(tr("&Cloud..."), "exportCloudAction", "cloud");
  occupancy_ = add(tr("&Occupancy Grid..."), "exportOccupancyAction", "occupancy");
  trajectory_ = add(tr("&Trajectory..."), "exportTrajectoryAction", "trajectory");
  menu_->addSeparator();
  QAction* shot = menu_->addAction(tr("&Screenshot of the View..."));
  shot->setObjectName(QStringLiteral("exportScreenshotAction"));
  shot->setToolTip(tr("Save the 3-D view as a PNG at a size you choose"));
  connect(shot, &QAction::triggered, this, [this] {
    const QString file = saveViewScreenshotFromDialog(window_, window_->viewport());
    if (!file.isEmpty()) window_->statusBar()->showMessage(tr("Screenshot saved: %1").arg(file));
  });

  bar_ = new QProgressBar(window);
  bar_->setObjectName(QStringLiteral("exportProgress"));
  bar_->setRange(0, 3);
  bar_->setMaximumWidth(160);
  bar_->hide();
  cancel_button_ = new QToolButton(window);
  cancel_button_->setObjectName(QStringLiteral("exportCancelButton"));
  cancel_button_->setText(tr("Cancel Export"));
  cancel_button_->hide();
  connect(cancel_button_, &QToolButton::clicked, this, &ResultExportMenu::cancel);
  window->statusBar()->addPermanentWidget(bar_);
  window->statusBar()->addPermanentWidget(cancel_button_);

  connect(window->reconstructionLayers(), &ReconstructionLayers::shown, this,
          &ResultExportMenu::updateActions);
  updateActions();
}

ResultExportMenu::~ResultExportMenu() {
  if (!thread_) return;
  progress_->cancel();
  thread_->wait();
  delete thread_;
}

void ResultExportMenu::updateActions() {
  const auto& result = window_->reconstructionLayers()->result();
  const fs::path dir = result ? result->out_dir : fs::path();
  // Each entry: enabled when the result folder holds its file, else the tooltip says why.
  auto set = [&](QAction* a, bool has, const QString& ok, const QString& missing) {
    const bool enabled = result && has && !thread_;
    a->setEnabled(enabled);
    if (!result)
      a->setToolTip(tr("No reconstruction result is shown."));
    else if (thread_)
      a->setToolTip(tr("An export is running."));
    else
      a->setToolTip(has ? ok : missing);
  };
  auto has = [&](const char* f) { return result && fs::is_regular_file(dir / f); };
  set(mesh_, has("mesh.ply"), tr("Export the mesh as PLY, OBJ (with MTL) or STL"),
      tr("This result has no mesh (mesh.ply): reconstruct with a mesher."));
  set(cloud_, has("dense.ply") || has("map.ply"),
      tr("Export the dense or the map cloud as PLY, PCD or LAS"),
      tr("This result has no cloud (dense.ply or map.ply)."));
  set(occupancy_, has("occupancy.bt"), tr("Export the occupancy grid as an OctoMap tree (.bt)"),
      tr("This result has no occupancy grid (occupancy.bt): reconstruct in offline mode."));
  set(trajectory_, has("trajectory.tum"), tr("Export the trajectory as TUM or CSV"),
      tr("This result has no trajectory (trajectory.tum)."));
}

void ResultExportMenu::exportFromDialog(const std::string& kind) {
  const auto& result = window_->reconstructionLayers()->result();
  if (!result || thread_) return;
  const std::vector<Choice> options = choices(kind, result->out_dir);
  if (options.empty()) return;
  QStringList filters;
  for (const auto& c : options) filters << c.filter;
  QSettings settings;
  QString folder = settings.value(QStringLiteral("paths/lastExportFolder")).toString();
  if (folder.isEmpty()) folder = qs(result->out_dir.parent_path());
  const QString start = folder + QLatin1Char('/') + qs(result->out_dir.filename()) +
                        QLatin1Char('-') + QString::fromStdString(options.front().what) +
                        QString::fromStdString(options.front().ext);
  QString filter = options.front().filter;
  const QString chosen = QFileDialog::getSaveFileName(window_, tr("Export"), start,
                                                      filters.join(QStringLiteral(";;")), &filter);
  if (chosen.isEmpty()) return;
  const Choice* choice = &options.front();
  for (const auto& c : options)
    if (c.filter == filter) choice = &c;
  fs::path file = chosen.toStdString();
  // The file's own extension when it is one this output exports as; else the filter's.
  if (!exportFormats(choice->what).count(lowercaseExtension(file))) file += choice->ext;
  settings.setValue(QStringLiteral("paths/lastExportFolder"), qs(file.parent_path()));
  QString error;
  if (!startExport(choice->what, file, &error)) finish(false, false, error);
}

bool ResultExportMenu::startExport(const std::string& what, const fs::path& file, QString* error) {
  const auto& result = window_->reconstructionLayers()->result();
  if (!result || thread_) {
    if (error)
      *error = result ? tr("An export is running.") : tr("No reconstruction result is shown.");
    return false;
  }
  ExportRequest request;
  request.input = result->out_dir;
  request.what = what;
  request.out = file;
  request.written_by = std::string("waterline ") + kVersion;
  file_ = file;
  last_error_.clear();
  progress_ = std::make_shared<Progress>();
  // Reports cross to the GUI thread queued: the bar and the status line are GUI widgets.
  progress_->setCallback([this](const std::string&, double fraction, const std::string& m) {
    const QString message = QString::fromStdString(m);
    QMetaObject::invokeMethod(
        this,
        [this, fraction, message] {
          bar_->setValue(int(fraction * 3 + 0.5));
          window_->statusBar()->showMessage(tr("Exporting: %1").arg(message));
        },
        Qt::QueuedConnection);
  });
  thread_ = QThread::create([this, request, progress = progress_] {
    bool ok = false, cancelled = false;
    QString message;
    try {
      const ExportSummary s = exportResult(request, *progress);
      ok = true;
      message = tr("Exported %1 (%2 %3) and %4")
                    .arg(qs(request.out), QString::number(s.count), QString::fromStdString(s.unit),
                         qs(s.side_file.filename()));
    } catch (const CancelledError&) {
      cancelled = true;
    } catch (const std::exception& e) {
      message = QString::fromStdString(e.what());
    }
    QMetaObject::invokeMethod(
        this, [this, ok, cancelled, message] { finish(ok, cancelled, message); },
        Qt::QueuedConnection);
  });
  thread_->setObjectName(QStringLiteral("resultExport"));
  bar_->setValue(0);
  bar_->show();
  cancel_button_->show();
  window_->statusBar()->showMessage(tr("Exporting %1...").arg(qs(file)));
  thread_->start();
  updateActions();
  return true;
}

void ResultExportMenu::cancel() {
  if (progress_) progress_->cancel();
}

void ResultExportMenu::finish(bool ok, bool cancelled, const QString& message) {
  if (thread_) {
    thread_->wait();  // it has sent its last message: the wait is immediate
    delete thread_;
    thread_ = nullptr;
  }
  bar_->hide();
  cancel_button_->hide();
  updateActions();
  if (ok) {
    window_->statusBar()->showMessage(message);
  } else if (cancelled) {
    window_->statusBar()->showMessage(tr("Export cancelled: %1 was not written").arg(qs(file_)));
  } else {
    last_error_ = message;
    window_->statusBar()->clearMessage();
    QMessageBox box(QMessageBox::Warning, tr("Cannot export"),
                    tr("Cannot write %1:\n%2").arg(qs(file_), message), QMessageBox::Ok, window_);
    box.setObjectName(QStringLiteral("exportErrorBox"));
    emit exportEnded(false);
    box.exec();
    return;
  }
  emit exportEnded(ok);
}

}  // namespace wl::gui
