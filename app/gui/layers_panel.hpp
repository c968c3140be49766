#pragma once
// The Layers dock: every layer of the viewport with a check box (widgets::LayerList),
// each with what it holds, and the occupied-probability threshold of the occupancy layer
// as a live slider (a display filter over the voxels read from occupancy.ply: instant,
// nothing re-runs). Voxels below the threshold the file was exported at are not in it;
// the panel says so, and Reconstruct with a lower occupancy_threshold brings them in
// (re-running only the cheap export stage). A check box colours the dense cloud, the voxels
// and the mesh by source (LiDAR blue, sonar red, both amber) instead.
#include <QStringList>
#include <QWidget>

class QCheckBox;
class QLabel;
class QSlider;

namespace wl::widgets {
class Layer;
class LayerList;
}  // namespace wl::widgets

namespace wl::gui {

class ReconstructionLayers;

class LayersPanel : public QWidget {
  Q_OBJECT
 public:
  // scan: the raw scan layer of the window, listed first.
  LayersPanel(widgets::Layer* scan, ReconstructionLayers* layers, QWidget* parent = nullptr);
  ~LayersPanel() override;

  widgets::LayerList* layerList() const { return list_; }
  // The command-line names of the listed layers, in list order: a layer's object name
  // without "Layer" (scan, map, dense, trajectory, occupancy, mesh).
  QStringList layerKeys() const;
  widgets::Layer* layerForKey(const QString& key) const;
  // Checks the named layers' boxes in the list and unchecks the others, as clicks would
  // (`waterline RESULT --layers`). False (nothing changed) with *unknown = the first
  // name that is not listed.
  bool showOnly(const QStringList& keys, QString* unknown = nullptr);
  QSlider* thresholdSlider() const { return slider_; }
  // The "colour by source" box, as a click would set it.
  void setColourBySource(bool on);
  // Threshold in [0, 1] (slider steps of 0.01).
  void setThreshold(double p);
  double threshold() const;

 private:
  void refreshDetails();
  void onSlider(int value);

  widgets::Layer* scan_;
  ReconstructionLayers* layers_;
  widgets::LayerList* list_;
  QSlider* slider_;
  QCheckBox* by_source_;
  QLabel* value_label_;
  QLabel* note_;
};

}  // namespace wl::gui
