#include "app/gui/main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QSignalBlocker>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoStack>

#include "app/gui/extrinsics_panel.hpp"
#include "app/gui/layers_panel.hpp"
#include "app/gui/measure_tool.hpp"
#include "app/gui/measurements.hpp"
#include "app/gui/measurements_panel.hpp"
#include "app/gui/preferences_dialog.hpp"
#include "app/gui/project_document.hpp"
#include "app/gui/project_session.hpp"
#include "app/gui/reconstruct_panel.hpp"
#include "app/gui/reconstruction_layers.hpp"
#include "app/gui/report_export.hpp"
#include "app/gui/result_export_menu.hpp"
#include "app/gui/scan_panel.hpp"
#include "core/common/error.hpp"
#include "core/common/progress.hpp"
#include "core/common/version.hpp"
#include "core/pipeline/pipeline.hpp"
#include "widgets/cloud_layer.hpp"
#include "widgets/measurement_overlay.hpp"
#include "widgets/parameter_panel.hpp"
#include "widgets/viewport.hpp"

namespace wl::gui {
namespace {

QString toQString(const std::filesystem::path& p) { return QString::fromStdString(p.string()); }

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      doc_(new ProjectDocument(this)),
      viewport_(new widgets::Viewport(this)),
      cloud_(new widgets::CloudLayer(tr("Scan"), this)),
      scan_panel_(new ScanPanel(this)),
      points_label_(new QLabel(this)),
      pick_label_(new QLabel(this)) {
  setObjectName(QStringLiteral("MainWindow"));
  setWindowTitle(tr("Waterline[*]"));
  setWindowIcon(QIcon(QStringLiteral(":/icons/waterline.svg")));
  viewport_->setObjectName(QStringLiteral("viewport"));
  cloud_->setObjectName(QStringLiteral("scanLayer"));  // `--layers scan`
  setCentralWidget(viewport_);
  viewport_->addLayer(cloud_);
  recon_layers_ = new ReconstructionLayers(viewport_, this);
  recon_layers_->setObjectName(QStringLiteral("reconstructionLayers"));
  doc_->setObjectName(QStringLiteral("projectDocument"));
  scan_panel_->setObjectName(QStringLiteral("scanPanel"));
  recon_panel_ = new ReconstructPanel(doc_->undoStack(), this);
  layers_panel_ = new LayersPanel(cloud_, recon_layers_, this);
  extrinsics_panel_ = new ExtrinsicsPanel(doc_->undoStack(), recon_panel_->parameterPanel(), doc_,
                                          recon_layers_, this);
  session_ = new ProjectSession(this);
  measurement_overlay_ = new widgets::MeasurementOverlay(viewport_);
  measurement_overlay_->setObjectName(QStringLiteral("measurementOverlay"));
  measure_tool_ = new MeasureTool(viewport_, measurement_overlay_, doc_->measurements(), this);
  measure_tool_->setObjectName(QStringLiteral("measureTool"));
  measurements_panel_ = new MeasurementsPanel(doc_->measurements(), measurement_overlay_, this);
  // Points picked on the old input mean nothing on a new one.
  connect(doc_, &ProjectDocument::inputChanged, measure_tool_, &MeasureTool::cancel);
  connect(measure_tool_, &MeasureTool::statusMessage, this,
          [this](const QString& m) { statusBar()->showMessage(m, 10000); });

  buildActions();
  buildDocks();
  buildToolBars();
  auto* bottom = new QToolBar(tr("Timeline"), this);
  bottom->setObjectName(QStringLiteral("timelineToolBar"));
  bottom->setMovable(false);
  bottom->addWidget(scan_panel_);
  addToolBar(Qt::BottomToolBarArea, bottom);

  points_label_->setObjectName(QStringLiteral("pointCount"));
  statusBar()->addPermanentWidget(pick_label_);
  statusBar()->addPermanentWidget(points_label_);
  points_label_->setText(tr("No scan loaded"));

  connect(scan_panel_, &ScanPanel::scanRequested, doc_, &ProjectDocument::setCurrentScan);
  connect(doc_, &ProjectDocument::viewChanged, this, [this] {
    syncControls();
    showCurrentScan();
  });
  connect(viewport_, &widgets::Viewport::pointPicked, this, &MainWindow::showPicked);

  QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
  syncControls();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  session_->addFileActions(file);
  file->addSeparator();
  file->addAction(tr("Open Reconstruction &Result Folder..."), this,
                  &MainWindow::openResultFromDialog);
  new ResultExportMenu(this, file);  // File > Export > Mesh, Cloud, Occupancy Grid, Trajectory
  new ReportExport(this, file);      // File > Export Report...
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = doc_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = doc_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  QAction* prefs = edit->addAction(tr("&Preferences..."), this, [this] {
    PreferencesDialog dialog(this);
    dialog.exec();
  });
  prefs->setObjectName(QStringLiteral("actionPreferences"));
  prefs->setMenuRole(QAction::PreferencesRole);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(tr("&Reset View"), viewport_, &widgets::Viewport::resetCamera);
  QAction* next = view->addAction(tr("&Next Scan"), this,
                                  [this] { doc_->setCurrentScan(doc_->view().current_scan + 1); });
  next->setShortcut(QKeySequence(Qt::Key_PageDown));
  QAction* prev = view->addAction(tr("&Previous Scan"), this,
                                  [this] { doc_->setCurrentScan(doc_->view().current_scan - 1); });
  prev->setShortcut(QKeySequence(Qt::Key_PageUp));

  QMenu* measure = menuBar()->addMenu(tr("&Measure"));
  measure->addAction(measure_tool_->toggleAction());
  measure->addSeparator();
  for (QAction* a : measure_tool_->kindActions()) measure->addAction(a);

  QMenu* recon = menuBar()->addMenu(tr("&Reconstruction"));
  recon->addAction(recon_panel_->reconstructAction());
  QAction* cancel =
      recon->addAction(tr("&Cancel Reconstruction"), recon_panel_, &ReconstructPanel::cancel);
  cancel->setShortcut(QKeySequence(Qt::Key_Escape));
  cancel->setEnabled(false);
  connect(recon_panel_, &ReconstructPanel::runningChanged, cancel, &QAction::setEnabled);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Waterline"), this, [this] {
    QMessageBox::about(this, tr("About Waterline"),
                       tr("<b>Waterline %1</b><p>Inspection workbench for partially submerged "
                          "marine structures.</p><p>Viewport: drag to rotate, middle-drag or "
                          "Shift-drag to pan, wheel or right-drag to zoom, <b>r</b> resets the "
                          "view, <b>p</b> picks the point under the cursor.</p>")
                           .arg(QString::fromLatin1(wl::kVersion)));
  });
}

void MainWindow::buildDocks() {
  recon_dock_ = new QDockWidget(tr("Reconstruct"), this);
  recon_dock_->setObjectName(QStringLiteral("reconstructDock"));
  recon_dock_->setWidget(recon_panel_);
  addDockWidget(Qt::RightDockWidgetArea, recon_dock_);
  layers_dock_ = new QDockWidget(tr("Layers"), this);
  layers_dock_->setObjectName(QStringLiteral("layersDock"));
  layers_dock_->setWidget(layers_panel_);
  addDockWidget(Qt::LeftDockWidgetArea, layers_dock_);
  measurements_dock_ = new QDockWidget(tr("Measurements"), this);
  measurements_dock_->setObjectName(QStringLiteral("measurementsDock"));
  measurements_dock_->setWidget(measurements_panel_);
  addDockWidget(Qt::LeftDockWidgetArea, measurements_dock_);
  extrinsics_dock_ = new QDockWidget(tr("Extrinsics"), this);
  extrinsics_dock_->setObjectName(QStringLiteral("extrinsicsDock"));
  // In a scroll area: the dock shares the left side with the Layers dock and must not
  // raise the window's minimum height (small windows and screenshots keep their size).
  auto* scroll = new QScrollArea(extrinsics_dock_);
  scroll->setObjectName(QStringLiteral("extrinsicsScroll"));
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(extrinsics_panel_);
  extrinsics_dock_->setWidget(scroll);
  addDockWidget(Qt::LeftDockWidgetArea, extrinsics_dock_);
  // Narrow docks by default: the view gets most of the window (restoreState may override).
  resizeDocks({layers_dock_, recon_dock_}, {260, 320}, Qt::Horizontal);
  QMenu* view = nullptr;
  for (QAction* a : menuBar()->actions())
    if (a->menu() && a->text() == tr("&View")) view = a->menu();
  if (view) {
    view->addSeparator();
    view->addAction(recon_dock_->toggleViewAction());
    view->addAction(layers_dock_->toggleViewAction());
    view->addAction(measurements_dock_->toggleViewAction());
    view->addAction(extrinsics_dock_->toggleViewAction());
  }
  // Each result shown (and clear()) goes to the tuning: a combined result is tuned, any
  // other says why not.
  connect(recon_layers_, &ReconstructionLayers::shown, this, [this] {
    const auto& r = recon_layers_->result();
    if (r.get() != tuned_result_) {
      tuned_result_ = r.get();
      extrinsics_panel_->setResult(r);
    }
  });
  connect(recon_panel_, &ReconstructPanel::statusMessage, this,
          [this](const QString& m) { statusBar()->showMessage(m, 10000); });
  connect(recon_panel_, &ReconstructPanel::resultReady, this,
          [this](std::shared_ptr<const ReconstructionResult> r) {
            recon_error_.clear();
            showReconstruction(std::move(r));
            emit reconstructionEnded(true);
          });
  connect(recon_panel_->job(), &ReconstructJob::failed, this, [this](const QString& m) {
    recon_error_ = m;
    emit reconstructionEnded(false);
  });
  connect(recon_panel_->job(), &ReconstructJob::cancelled, this, [this] {
    recon_error_ = tr("cancelled");
    emit reconstructionEnded(false);
  });
}

void MainWindow::setDemoInput(bool demo) { recon_panel_->setInput(doc_->inputPath(), demo); }

bool MainWindow::startReconstruction() { return recon_panel_->startReconstruction(); }

bool MainWindow::isReconstructing() const { return recon_panel_->isRunning(); }

bool MainWindow::openResult(const std::filesystem::path& dir, QString* error) {
  try {
    auto r = std::make_shared<ReconstructionResult>(
        loadReconstructionResult(dir, kDenseDisplayBudget, Progress::null()));
    if (r->files.empty())
      throw InputError(
          dir, "no reconstruction output (trajectory.tum, map.ply, dense.ply, ...) in this folder");
    showReconstruction(std::move(r));
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    statusBar()->showMessage(
        tr("Cannot open result %1: %2").arg(toQString(dir), QString::fromStdString(e.what())));
    return false;
  }
}

void MainWindow::openResultFromDialog() {
  const QString dir =
      QFileDialog::getExistingDirectory(this, tr("Open Reconstruction Result Folder"));
  if (dir.isEmpty()) return;
  QString error;
  if (!openResult(dir.toStdString(), &error))
    QMessageBox::warning(this, tr("Cannot open"), tr("Cannot open %1:\n%2").arg(dir, error));
}

void MainWindow::showReconstruction(std::shared_ptr<const ReconstructionResult> r) {
  if (!r) return;
  recon_layers_->show(r);
  measurements_panel_->showResult(*r);
  // The raw scan is in its sensor frame, not the map frame: hidden once a result shows
  // (one click in the layer list brings it back).
  cloud_->setVisible(false);
  if (!result_framed_) {
    viewport_->resetCamera();
    result_framed_ = true;
  }
  points_label_->setText(summaryText(*r));
}

void MainWindow::buildToolBars() {
  auto* bar = addToolBar(tr("Display"));
  bar->setObjectName(QStringLiteral("displayToolBar"));
  bar->addWidget(new QLabel(tr("Colour by "), bar));
  colouring_box_ = new QComboBox(bar);
  colouring_box_->setObjectName(QStringLiteral("colouring"));
  colouring_box_->addItem(tr("Height"), static_cast<int>(widgets::CloudColouring::Height));
  colouring_box_->addItem(tr("Intensity"), static_cast<int>(widgets::CloudColouring::Intensity));
  colouring_box_->addItem(tr("Single colour"), static_cast<int>(widgets::CloudColouring::Uniform));
  bar->addWidget(colouring_box_);
  colour_map_box_ = new QComboBox(bar);
  colour_map_box_->setObjectName(QStringLiteral("colourMap"));
  colour_map_box_->addItem(tr("Viridis"), static_cast<int>(widgets::ColourMap::Viridis));
  colour_map_box_->addItem(tr("Inferno"), static_cast<int>(widgets::ColourMap::Inferno));
  colour_map_box_->addItem(tr("Cool-warm"), static_cast<int>(widgets::ColourMap::CoolWarm));
  colour_map_box_->addItem(tr("Grey"), static_cast<int>(widgets::ColourMap::Grey));
  bar->addWidget(colour_map_box_);
  bar->addSeparator();
  bar->addWidget(new QLabel(tr("Point size "), bar));
  point_size_box_ = new QDoubleSpinBox(bar);
  point_size_box_->setObjectName(QStringLiteral("pointSize"));
  point_size_box_->setRange(1.0, 20.0);
  point_size_box_->setSingleStep(0.5);
  point_size_box_->setDecimals(1);
  point_size_box_->setSuffix(tr(" px"));
  bar->addWidget(point_size_box_);
  bar->addSeparator();
  accumulate_box_ = new QCheckBox(tr("All scans so far"), bar);
  accumulate_box_->setObjectName(QStringLiteral("accumulate"));
  accumulate_box_->setToolTip(
      tr("Show scans 1..current merged (raw, unregistered) instead of the current scan only"));
  bar->addWidget(accumulate_box_);

  connect(colouring_box_, qOverload<int>(&QComboBox::activated), this, [this](int i) {
    doc_->setColouring(static_cast<widgets::CloudColouring>(colouring_box_->itemData(i).toInt()));
  });
  connect(colour_map_box_, qOverload<int>(&QComboBox::activated), this, [this](int i) {
    doc_->setColourMap(static_cast<widgets::ColourMap>(colour_map_box_->itemData(i).toInt()));
  });
  connect(point_size_box_, qOverload<double>(&QDoubleSpinBox::valueChanged), doc_,
          &ProjectDocument::setPointSize);
  connect(accumulate_box_, &QCheckBox::toggled, doc_, &ProjectDocument::setAccumulate);

  auto* measure = addToolBar(tr("Measure"));
  measure->setObjectName(QStringLiteral("measureToolBar"));
  measure->addAction(measure_tool_->toggleAction());
  for (QAction* a : measure_tool_->kindActions()) measure->addAction(a);
}

bool MainWindow::openInput(const std::filesystem::path& input, QString* error, int first_scan) {
  return openWith(
      input, [&] { doc_->open(input, first_scan); }, error);
}

bool MainWindow::openProjectInput(const Project& project, const std::filesystem::path& file,
                                  QString* error) {
  return openWith(
      project.input, [&] { doc_->openProject(project, file); }, error);
}

bool MainWindow::openWith(const std::filesystem::path& input,
                          const std::function<void()>& open_document, QString* error) {
  if (recon_panel_->isRunning()) recon_panel_->cancel();  // its result belongs to the old input
  cache_.reset();
  camera_framed_ = false;
  result_framed_ = false;
  try {
    open_document();
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    statusBar()->showMessage(
        tr("Cannot open %1: %2").arg(toQString(input), QString::fromStdString(e.what())));
    return false;
  }
  scan_panel_->setScanCount(static_cast<int>(doc_->scanCount()));
  recon_layers_->clear();
  measurements_panel_->clearResult();
  cloud_->setVisible(true);
  recon_panel_->setInput(doc_->inputPath());
  // Keys left unset show what a run on this input uses (the mission's sonar extrinsics).
  recon_panel_->parameterPanel()->setInputDefaults(
      effectiveParameters(ParameterSet{}, doc_->sequence()));
  QSettings().setValue(QStringLiteral("paths/lastInput"), toQString(input));
  showCurrentScan();
  return load_error_.isEmpty();
}

void MainWindow::showCurrentScan() {
  if (!doc_->hasInput() || doc_->scanCount() == 0) return;
  const auto& view = doc_->view();
  const auto index = static_cast<std::size_t>(view.current_scan);
  const ScanSequence& seq = doc_->sequence();
  scan_panel_->setCurrent(view.current_scan, seq.timestamp(index),
                          toQString(seq.file(index).filename()));
  cloud_->setColouring(view.colouring);
  cloud_->setColourMap(view.colour_map);
  cloud_->setPointSize(view.point_size_px);
  try {
    const ScanCloud shown = cache_.get(seq, index, view.accumulate);
    cloud_->setCloud(*shown.cloud);
    load_error_.clear();
    QString text = tr("%L1 points").arg(shown.cloud->size());
    if (view.accumulate)
      text += tr(" from %n scan(s)", nullptr, static_cast<int>(shown.scans_merged));
    if (shown.scans_skipped)
      text += tr(", %n scan(s) over the memory budget not shown", nullptr,
                 static_cast<int>(shown.scans_skipped));
    if (view.colouring == widgets::CloudColouring::Intensity && !cloud_->hasIntensity())
      text += tr(" (no intensity in this scan)");
    points_label_->setText(text);
  } catch (const std::exception& e) {
    load_error_ = QString::fromStdString(e.what());
    cloud_->setCloud(PointCloud{});
    points_label_->setText(tr("Scan %1 not shown").arg(view.current_scan + 1));
    statusBar()->showMessage(load_error_);
  }
  if (!camera_framed_ && cloud_->pointCount() > 0) {
    viewport_->resetCamera();
    camera_framed_ = true;
  }
}

void MainWindow::syncControls() {
  const auto& view = doc_->view();
  const QSignalBlocker b1(colouring_box_), b2(colour_map_box_), b3(point_size_box_),
      b4(accumulate_box_);
  colouring_box_->setCurrentIndex(colouring_box_->findData(static_cast<int>(view.colouring)));
  colour_map_box_->setCurrentIndex(colour_map_box_->findData(static_cast<int>(view.colour_map)));
  point_size_box_->setValue(view.point_size_px);
  accumulate_box_->setChecked(view.accumulate);
}

void MainWindow::showPicked(const QVector3D& p) {
  pick_label_->setText(tr("picked (%1, %2, %3) m")
                           .arg(p.x(), 0, 'f', 3)
                           .arg(p.y(), 0, 'f', 3)
                           .arg(p.z(), 0, 'f', 3));
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!session_->maybeSave()) {  // Cancel: the window stays
    e->ignore();
    return;
  }
  session_->endSession();
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  e->accept();
}

}  // namespace wl::gui
