#pragma once
// A layer is one thing drawn in a Viewport (a cloud, a trajectory, later an occupancy
// grid or a mesh). It owns its VTK props, which are fixed at construction: the viewport
// adds them to its renderer once and removes them when the layer goes away. What a layer
// shows changes through its own setters, which emit changed() so every viewport showing
// it repaints. Subclasses: CloudLayer, TrajectoryLayer (occupancy and mesh layers later).
#include <vtkSmartPointer.h>

#include <QObject>
#include <QString>
#include <optional>
#include <vector>

#include "core/geometry/bounds.hpp"

class vtkActor;
class vtkProp;

namespace wl::widgets {

class Layer : public QObject {
  Q_OBJECT
 public:
  explicit Layer(QString name, QObject* parent = nullptr);
  ~Layer() override;

  const QString& name() const { return name_; }
  bool isVisible() const { return visible_; }
  void setVisible(bool visible);

  // 3-D props (actors) drawn in the scene, and 2-D overlays (scalar bars, legends).
  const std::vector<vtkSmartPointer<vtkProp>>& sceneProps() const { return scene_props_; }
  const std::vector<vtkSmartPointer<vtkProp>>& overlayProps() const { return overlay_props_; }

  // Device pixels per logical pixel of the viewport showing the layer (high-DPI):
  // sizes given in pixels (point size, line width) are scaled by it.
  void setDevicePixelRatio(double ratio);
  double devicePixelRatio() const { return device_pixel_ratio_; }

  // World bounds of what the layer shows, for "reset view"; nullopt when empty.
  virtual std::optional<Bounds3f> bounds() const = 0;
  // What "reset view" frames: bounds() unless a layer with scattered outliers (clouds,
  // voxels: water returns) narrows it to where nearly all of its content is.
  virtual std::optional<Bounds3f> framingBounds() const { return bounds(); }
  // The actor whose input points are what the layer shows as points or vertices, for the
  // Measure tool's picking (Viewport::pickShownPoint); nullptr: nothing to pick on.
  virtual vtkActor* pickActor() const { return nullptr; }

 signals:
  // Something visible changed: viewports showing the layer repaint.
  void changed();

 protected:
  void addSceneProp(vtkProp* prop);
  void addOverlayProp(vtkProp* prop);
  // Called by setVisible(); overlays may stay hidden when the subclass wants.
  virtual void applyVisibility();
  // Called when the device pixel ratio changes: re-apply pixel sizes.
  virtual void applyPixelSizes() {}

 private:
  QString name_;
  bool visible_ = true;
  double device_pixel_ratio_ = 1.0;
  std::vector<vtkSmartPointer<vtkProp>> scene_props_;
  std::vector<vtkSmartPointer<vtkProp>> overlay_props_;
};

}  // namespace wl::widgets
