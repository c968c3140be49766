#pragma once
// The layers of a reconstruction in the main window's viewport (issues 4 and 5): merged
// map, dense cloud, trajectory with the rejected scans marked red, occupancy voxels
// coloured by probability (blue low, red high) filtered by the occupied threshold, and
// the mesh, shaded. show() fills them from one ReconstructionResult; a layer whose file
// the result lacks stays empty (and is listed greyed out). The first result after
// clear() shows the trajectory and the most finished product only (mesh, else occupancy,
// else dense cloud, else map); later results keep the user's check boxes.
#include <QObject>
#include <QString>
#include <memory>

#include "app/gui/reconstruction_result.hpp"

namespace wl::widgets {
class CloudLayer;
class Layer;
class MeshLayer;
class OccupancyLayer;
class TrajectoryLayer;
class Viewport;
}  // namespace wl::widgets

namespace wl::gui {

class ReconstructionLayers : public QObject {
  Q_OBJECT
 public:
  // Adds the (empty) layers to viewport, which owns them.
  explicit ReconstructionLayers(widgets::Viewport* viewport, QObject* parent = nullptr);
  ~ReconstructionLayers() override;

  void show(std::shared_ptr<const ReconstructionResult> result);
  const std::shared_ptr<const ReconstructionResult>& result() const { return result_; }
  // Forgets the result; the next show() applies the default visibility again.
  void clear();

  // The dense cloud, the voxels and the mesh coloured by source (LiDAR blue, sonar red,
  // voxels of both amber: widgets::sourceRgb) instead of by height / probability / shading.
  // A display choice; layers without sources keep their own colouring.
  void setColourBySource(bool on);
  bool colourBySource() const { return by_source_; }

  // Occupied-probability threshold of the voxel layer (a display filter: instant).
  void setThreshold(double p);
  double threshold() const;

  widgets::CloudLayer* mapLayer() const { return map_; }
  widgets::CloudLayer* denseLayer() const { return dense_; }
  widgets::TrajectoryLayer* trajectoryLayer() const { return trajectory_; }
  widgets::OccupancyLayer* occupancyLayer() const { return occupancy_; }
  widgets::MeshLayer* meshLayer() const { return mesh_; }
  // "Sonar (tuning)": the sonar detections re-projected with the Extrinsics dock's values
  // (ExtrinsicsPanel fills it; empty until a combined result is tuned, cleared with it).
  widgets::CloudLayer* sonarTuningLayer() const { return tuning_; }
  // In the order the layer list shows them.
  QList<widgets::Layer*> layers() const;
  // "12,345 points", "40 poses, 2 rejected", ... (empty when the layer is empty).
  QString detail(widgets::Layer* layer) const;

 signals:
  void shown();  // after show() / clear(): layer details changed

 private:
  widgets::Viewport* viewport_;
  widgets::CloudLayer* map_;
  widgets::CloudLayer* dense_;
  widgets::TrajectoryLayer* trajectory_;
  widgets::OccupancyLayer* occupancy_;
  widgets::MeshLayer* mesh_;
  widgets::CloudLayer* tuning_;
  std::shared_ptr<const ReconstructionResult> result_;
  bool defaults_applied_ = false;  // first result since clear(): default visibility set
  bool by_source_ = false;
};

}  // namespace wl::gui
