#pragma once
// The 3-D view: a QOpenGLWidget hosting a vtkGenericOpenGLRenderWindow (our own Qt6
// host; Debian's VTK Qt module is Qt5-only, docs/architecture.md "Build facts").
// Mouse, wheel and keys reach a vtkGenericRenderWindowInteractor with ViewportStyle
// (rotate, pan, zoom; r reset view; p pick). Sizes are in device pixels, so high-DPI
// screens render at full resolution. Several viewports can live in one window: each has
// its own context, render window and renderer. Layers are shared objects; a viewport
// only adds their props to its renderer.
// Call wl::widgets::setDefaultSurfaceFormat() before the QApplication is constructed.
#include <QColor>
#include <QList>
#include <QOpenGLWidget>
#include <QPointF>
#include <QVector3D>
#include <memory>
#include <optional>

#include "widgets/camera_framing.hpp"
#include "widgets/layer.hpp"

class vtkRenderer;
class vtkGenericOpenGLRenderWindow;
class vtkRenderWindowInteractor;
class QSurface;

namespace wl::widgets {

class Viewport : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit Viewport(QWidget* parent = nullptr);
  ~Viewport() override;

  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkRenderWindowInteractor* interactor() const;

  // Shows a layer. A layer without a QObject parent becomes a child of the viewport.
  void addLayer(Layer* layer);
  void removeLayer(Layer* layer);
  QList<Layer*> layers() const;

  // Frames the visible layers from the current preset's direction (falls back to VTK's
  // prop bounds when none has bounds).
  void resetCamera();
  // Makes preset the current direction and frames the visible layers from it (r too).
  void setViewPreset(ViewPreset preset);
  // Frames these layers (visible or not) from the current preset's direction: pictures
  // of different layers with the same camera (`waterline --frame`).
  void frameLayers(const QList<Layer*>& layers);
  ViewPreset viewPreset() const { return preset_; }
  // The scene's z axis points down (a LiDAR mounted upside down, like the simulated
  // kayak's, makes its first scan's frame, the map frame, z-down): the presets turn the
  // scene 180 degrees about x, so "above" is -z. Takes effect at the next framing.
  void setZDown(bool z_down) { z_down_ = z_down; }
  bool zDown() const { return z_down_; }
  // Vertical gradient background.
  void setBackground(const QColor& bottom, const QColor& top);

  // The world point drawn nearest to pos (logical widget pixels); nullopt if none there.
  std::optional<QVector3D> pickPoint(const QPoint& pos);

  // The Measure tool's pick: the shown point (a point of a visible cloud, a vertex of a
  // visible mesh: layers with a pickActor()) nearest to pos (logical widget pixels) within
  // radius_px logical pixels, by pickNearestOnScreen (widgets/measure_geometry.hpp); the
  // exact stored point in the map frame, or nullopt when there is none within the radius.
  std::optional<QVector3D> pickShownPoint(const QPoint& pos, double radius_px = 6.0);
  // Where a world point lands in the widget (logical pixels, y down); nullopt when it is
  // behind the camera. The inverse of what pickShownPoint does to its candidates.
  std::optional<QPointF> worldToWidget(const QVector3D& world);

  // Number of frames painted so far (tests wait on it).
  int frameCount() const { return frames_; }

 signals:
  void pointPicked(const QVector3D& world);
  void frameRendered();

 protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int w, int h) override;
  bool event(QEvent* e) override;

 private:
  void releaseGraphics();
  void syncSize();
  void pickAtDisplay(int x, int y);

  struct Vtk;
  std::unique_ptr<Vtk> vtk_;
  QSurface* surface_ = nullptr;
  bool gl_ready_ = false;
  bool camera_set_ = false;
  ViewPreset preset_ = ViewPreset::Iso;
  bool z_down_ = false;
  int frames_ = 0;
};

}  // namespace wl::widgets
