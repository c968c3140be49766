#pragma once
// Waterline's main window: the 3-D viewport with the current scan (or all scans so far),
// the scan timeline, display controls (colour by height / intensity, colour map, point
// size, accumulate), the File menu's project files (ProjectSession: New, Open, Open
// Recent, Save, Save As, autosave), Edit > Undo / Redo of the document's edits, and a
// status bar with the point count and the last picked point. The Reconstruct dock
// (parameters, Reconstruct, progress, Cancel) runs the pipeline in the background and the
// Layers dock shows its result as layers: merged map, dense cloud, trajectory with the
// rejected scans, occupancy voxels with a live threshold, mesh (issues 4 and 5). The
// Measure menu and toolbar (MeasureTool) pick points in the view for a point's
// coordinates, a distance or a polyline length; the Measurements dock lists them.
// The Extrinsics dock tunes the sonar-to-LiDAR extrinsics of a combined result by hand
// (ExtrinsicsPanel).
#include <QMainWindow>
#include <filesystem>
#include <functional>
#include <memory>

#include "app/gui/scan_cloud_cache.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QDockWidget;
class QLabel;

namespace wl::widgets {
class CloudLayer;
class MeasurementOverlay;
class Viewport;
}  // namespace wl::widgets

namespace wl {
struct Project;
}

namespace wl::gui {

class ExtrinsicsPanel;
class LayersPanel;
class MeasureTool;
class MeasurementsPanel;
class ProjectDocument;
class ProjectSession;
class ReconstructPanel;
class ReconstructionLayers;
struct ReconstructionResult;
class ScanPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a mission or scan folder. On failure returns false and puts the reason in
  // *error (no dialog: callers decide how to show it). first_scan: 0-based index shown
  // first (the camera frames it).
  bool openInput(const std::filesystem::path& input, QString* error = nullptr, int first_scan = 0);
  // Opens a project's input with its view (ProjectSession::openProject applies the rest);
  // file: the project file it came from (empty: untitled). False with *error.
  bool openProjectInput(const Project& project, const std::filesystem::path& file,
                        QString* error = nullptr);

  // Marks the open input as the demo mission: its results go to demo::resultDir(), the
  // folder `waterline-cli demo` writes, so both share the stage cache.
  void setDemoInput(bool demo);
  // Runs the reconstruction of the open input in the background (Reconstruct action);
  // false when none is open or one is running.
  bool startReconstruction();
  bool isReconstructing() const;
  // Shows the outputs found in a result folder (docs/contract.md file names) without running
  // anything. False with *error on a bad file.
  bool openResult(const std::filesystem::path& dir, QString* error = nullptr);
  void showReconstruction(std::shared_ptr<const ReconstructionResult> result);

  // The parts the application itself reaches (result view, screenshots, --demo). Tests
  // find widgets and layers by object name (docs/architecture.md, "Testing the GUI").
  ProjectDocument* document() const { return doc_; }
  ProjectSession* session() const { return session_; }
  ReconstructPanel* reconstructPanel() const { return recon_panel_; }
  LayersPanel* layersPanel() const { return layers_panel_; }
  ReconstructionLayers* reconstructionLayers() const { return recon_layers_; }
  QDockWidget* reconstructDock() const { return recon_dock_; }
  QDockWidget* layersDock() const { return layers_dock_; }
  QDockWidget* measurementsDock() const { return measurements_dock_; }
  MeasureTool* measureTool() const { return measure_tool_; }
  MeasurementsPanel* measurementsPanel() const { return measurements_panel_; }
  ExtrinsicsPanel* extrinsicsPanel() const { return extrinsics_panel_; }
  QDockWidget* extrinsicsDock() const { return extrinsics_dock_; }
  widgets::Viewport* viewport() const { return viewport_; }
  // Why the last reconstruction failed (empty after a success or before any run).
  const QString& lastReconstructError() const { return recon_error_; }
  // Why the last scan could not be shown (empty when it was).
  const QString& lastLoadError() const { return load_error_; }

 protected:
  void closeEvent(QCloseEvent* e) override;

 private:
  void buildActions();
  void buildToolBars();
  // Shared by openInput and openProjectInput: open_document opens the document (throws).
  bool openWith(const std::filesystem::path& input, const std::function<void()>& open_document,
                QString* error);
  void showCurrentScan();
  void syncControls();
  void showPicked(const QVector3D& p);
  void buildDocks();
  void openResultFromDialog();

 signals:
  // A reconstruction ended: finished (ok), failed or was cancelled (!ok).
  void reconstructionEnded(bool ok);

 private:
  ProjectDocument* doc_;
  ProjectSession* session_ = nullptr;
  widgets::Viewport* viewport_;
  widgets::CloudLayer* cloud_;
  ScanPanel* scan_panel_;
  QComboBox* colouring_box_ = nullptr;
  QComboBox* colour_map_box_ = nullptr;
  QDoubleSpinBox* point_size_box_ = nullptr;
  QCheckBox* accumulate_box_ = nullptr;
  QLabel* points_label_;
  QLabel* pick_label_;
  ScanCloudCache cache_;
  QString load_error_;
  QString recon_error_;
  bool camera_framed_ = false;
  bool result_framed_ = false;
  ReconstructionLayers* recon_layers_ = nullptr;
  ReconstructPanel* recon_panel_ = nullptr;
  LayersPanel* layers_panel_ = nullptr;
  QDockWidget* recon_dock_ = nullptr;
  QDockWidget* layers_dock_ = nullptr;
  widgets::MeasurementOverlay* measurement_overlay_ = nullptr;
  MeasureTool* measure_tool_ = nullptr;
  MeasurementsPanel* measurements_panel_ = nullptr;
  QDockWidget* measurements_dock_ = nullptr;
  ExtrinsicsPanel* extrinsics_panel_ = nullptr;
  QDockWidget* extrinsics_dock_ = nullptr;
  const ReconstructionResult* tuned_result_ = nullptr;  // the result the Extrinsics dock has
};

}  // namespace wl::gui
