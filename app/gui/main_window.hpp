#pragma once
// Waterline's main window: the 3-D viewport with the current scan (or all scans so far),
// the scan timeline, display controls (colour by height / intensity, colour map, point
// size, accumulate), File > Open, Edit > Undo / Redo of the document's view edits, and a
// status bar with the point count and the last picked point.
#include <QMainWindow>
#include <filesystem>

#include "app/gui/scan_cloud_cache.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace wl::widgets {
class CloudLayer;
class Viewport;
}  // namespace wl::widgets

namespace wl::gui {

class ProjectDocument;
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

  ProjectDocument* document() const { return doc_; }
  widgets::Viewport* viewport() const { return viewport_; }
  widgets::CloudLayer* cloudLayer() const { return cloud_; }
  ScanPanel* scanPanel() const { return scan_panel_; }
  QComboBox* colouringBox() const { return colouring_box_; }
  QDoubleSpinBox* pointSizeBox() const { return point_size_box_; }
  QCheckBox* accumulateBox() const { return accumulate_box_; }
  // Why the last scan could not be shown (empty when it was).
  const QString& lastLoadError() const { return load_error_; }

 protected:
  void closeEvent(QCloseEvent* e) override;

 private:
  void buildActions();
  void buildToolBars();
  void openFromDialog();
  void showCurrentScan();
  void syncControls();
  void showPicked(const QVector3D& p);

  ProjectDocument* doc_;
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
  bool camera_framed_ = false;
};

}  // namespace wl::gui
