#include "widgets/viewport.hpp"

#include <QtGui/qopengl.h>
#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkOpenGLState.h>
#include <vtkPointPicker.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkProp.h>
#include <vtkRenderer.h>

#include <QEvent>
#include <QOpenGLContext>
#include <algorithm>
#include <cmath>

#include "widgets/camera_framing.hpp"
#include "widgets/interactor_bridge.hpp"
#include "widgets/measure_geometry.hpp"
#include "widgets/viewport_style.hpp"

namespace wl::widgets {
struct Viewport::Vtk {
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window =
      vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor =
      vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  vtkSmartPointer<ViewportStyle> style = vtkSmartPointer<ViewportStyle>::New();
  vtkSmartPointer<vtkPointPicker> picker = vtkSmartPointer<vtkPointPicker>::New();
  vtkSmartPointer<vtkCallbackCommand> make_current = vtkSmartPointer<vtkCallbackCommand>::New();
  vtkSmartPointer<vtkCallbackCommand> is_current = vtkSmartPointer<vtkCallbackCommand>::New();
  vtkSmartPointer<vtkCallbackCommand> render_request = vtkSmartPointer<vtkCallbackCommand>::New();
  struct Entry {
    Layer* layer;  // raw: also used after the layer's destroyed() signal
    std::vector<vtkSmartPointer<vtkProp>> props;
  };
  std::vector<Entry> entries;
};

Viewport::Viewport(QWidget* parent) : QOpenGLWidget(parent), vtk_(std::make_unique<Vtk>()) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(64, 64);
  auto& v = *vtk_;
  v.window->SetOwnContext(false);         // Qt owns the context
  v.window->SetReadyForRendering(false);  // until initializeGL
  v.window->SetFrameBlitModeToNoBlit();   // paintGL blits into the widget's FBO
  v.window->AddRenderer(v.renderer);
  v.renderer->GradientBackgroundOn();
  setBackground(QColor(18, 22, 30), QColor(58, 68, 88));

  // VTK asks to make the context current: the widget's context on its own surface, NOT
  // QOpenGLWidget::makeCurrent(), which would rebind the widget FBO under VTK.
  v.make_current->SetClientData(this);
  v.make_current->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    auto* w = static_cast<Viewport*>(self);
    if (QOpenGLContext* ctx = w->context(); ctx && w->surface_) ctx->makeCurrent(w->surface_);
  });
  v.window->AddObserver(vtkCommand::WindowMakeCurrentEvent, v.make_current);
  v.is_current->SetClientData(this);
  v.is_current->SetCallback([](vtkObject*, unsigned long, void* self, void* call_data) {
    auto* w = static_cast<Viewport*>(self);
    QOpenGLContext* ctx = w->context();
    *static_cast<bool*>(call_data) =
        ctx && QOpenGLContext::currentContext() == ctx && ctx->surface() == w->surface_;
  });
  v.window->AddObserver(vtkCommand::WindowIsCurrentEvent, v.is_current);

  v.interactor->SetRenderWindow(v.window);
  v.interactor->SetInteractorStyle(v.style);
  v.interactor->SetPicker(v.picker);
  v.interactor->EnableRenderOff();  // renders go through Qt: update() -> paintGL
  v.render_request->SetClientData(this);
  v.render_request->SetCallback(
      [](vtkObject*, unsigned long, void* self, void*) { static_cast<Viewport*>(self)->update(); });
  v.interactor->AddObserver(vtkCommand::RenderEvent, v.render_request);
  v.picker->SetTolerance(0.005);  // fraction of the window diagonal
  v.style->SetDefaultRenderer(v.renderer);
  v.style->on_reset = [this] { resetCamera(); };
  v.style->on_pick = [this](int x, int y) { pickAtDisplay(x, y); };
}

Viewport::~Viewport() {
  releaseGraphics();
  auto& v = *vtk_;
  for (auto& e : v.entries) disconnect(e.layer, nullptr, this, nullptr);
  v.style->on_reset = nullptr;
  v.style->on_pick = nullptr;
  v.renderer->RemoveAllViewProps();
  v.interactor->RemoveAllObservers();
  v.interactor->SetInteractorStyle(nullptr);
  v.interactor->SetPicker(nullptr);
  v.window->RemoveAllObservers();
  v.window->RemoveRenderer(v.renderer);
  v.window->SetInteractor(nullptr);
  v.interactor->SetRenderWindow(nullptr);
}

vtkRenderer* Viewport::renderer() const { return vtk_->renderer; }
vtkGenericOpenGLRenderWindow* Viewport::renderWindow() const { return vtk_->window; }
vtkRenderWindowInteractor* Viewport::interactor() const { return vtk_->interactor; }

void Viewport::addLayer(Layer* layer) {
  if (!layer || std::any_of(vtk_->entries.begin(), vtk_->entries.end(),
                            [&](const auto& e) { return e.layer == layer; }))
    return;
  if (!layer->parent()) layer->setParent(this);
  Vtk::Entry entry{layer, {}};
  for (const auto& p : layer->sceneProps()) entry.props.push_back(p);
  for (const auto& p : layer->overlayProps()) entry.props.push_back(p);
  for (const auto& p : entry.props) vtk_->renderer->AddViewProp(p);
  vtk_->entries.push_back(std::move(entry));
  connect(layer, &Layer::changed, this, qOverload<>(&QWidget::update));
  connect(layer, &QObject::destroyed, this,
          [this](QObject* o) { removeLayer(static_cast<Layer*>(o)); });
  if (!camera_set_ && layer->bounds()) resetCamera();
  update();
}

void Viewport::removeLayer(Layer* layer) {
  auto& entries = vtk_->entries;
  auto it =
      std::find_if(entries.begin(), entries.end(), [&](const auto& e) { return e.layer == layer; });
  if (it == entries.end()) return;
  for (const auto& p : it->props) vtk_->renderer->RemoveViewProp(p);
  disconnect(layer, nullptr, this, nullptr);  // safe on a QObject being destroyed
  entries.erase(it);
  update();
}

QList<Layer*> Viewport::layers() const {
  QList<Layer*> out;
  for (const auto& e : vtk_->entries) out.append(e.layer);
  return out;
}

void Viewport::setViewPreset(ViewPreset preset) {
  preset_ = preset;
  resetCamera();
}

void Viewport::resetCamera() {
  QList<Layer*> visible;
  for (const auto& e : vtk_->entries)
    if (e.layer->isVisible()) visible.append(e.layer);
  frameLayers(visible);
}

void Viewport::frameLayers(const QList<Layer*>& layers) {
  Bounds3f b;
  for (Layer* l : layers)
    if (l)
      if (auto lb = l->framingBounds()) b.extend(*lb);
  if (b.valid()) {
    frameBox(vtk_->renderer, b, preset_, z_down_,
             width() > 0 && height() > 0 ? static_cast<double>(width()) / height() : 0.0);
    camera_set_ = true;
  } else {
    vtk_->renderer->ResetCamera();
  }
  vtk_->renderer->ResetCameraClippingRange();
  update();
}

void Viewport::setBackground(const QColor& bottom, const QColor& top) {
  vtk_->renderer->SetBackground(bottom.redF(), bottom.greenF(), bottom.blueF());
  vtk_->renderer->SetBackground2(top.redF(), top.greenF(), top.blueF());
  update();
}

std::optional<QVector3D> Viewport::pickPoint(const QPoint& pos) {
  syncSize();
  const double dpr = devicePixelRatioF();
  const int h = vtk_->window->GetSize()[1];
  const int x = static_cast<int>(pos.x() * dpr), y = h - 1 - static_cast<int>(pos.y() * dpr);
  vtk_->renderer->ResetCameraClippingRange();
  if (!vtk_->picker->Pick(x, y, 0.0, vtk_->renderer) || vtk_->picker->GetPointId() < 0)
    return std::nullopt;
  const double* p = vtk_->picker->GetPickPosition();
  return QVector3D(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
}

namespace {

Eigen::Matrix4d toEigen(vtkMatrix4x4* m) {
  Eigen::Matrix4d e;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) e(r, c) = m->GetElement(r, c);
  return e;
}

PickCamera pickCamera(vtkRenderer* renderer, int width_px, int height_px) {
  vtkCamera* cam = renderer->GetActiveCamera();
  PickCamera pc;
  pc.width_px = width_px;
  pc.height_px = height_px;
  pc.clip_from_world =
      toEigen(cam->GetCompositeProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1));
  pc.view_from_world = toEigen(cam->GetViewTransformMatrix());
  const double h = std::max(1, height_px);
  if (cam->GetParallelProjection()) {
    pc.pixel_size_base = 2.0 * cam->GetParallelScale() / h;
  } else {
    constexpr double kPi = 3.14159265358979323846;
    pc.pixel_size_per_depth = 2.0 * std::tan(cam->GetViewAngle() * kPi / 360.0) / h;
  }
  return pc;
}

}  // namespace

std::optional<QVector3D> Viewport::pickShownPoint(const QPoint& pos, double radius_px) {
  syncSize();
  auto& v = *vtk_;
  v.renderer->ResetCameraClippingRange();
  std::vector<PickSource> sources;
  std::vector<std::vector<float>> converted;  // copies of points not stored as floats
  converted.reserve(v.entries.size());
  for (const auto& e : v.entries) {
    if (!e.layer->isVisible()) continue;
    vtkActor* actor = e.layer->pickActor();
    if (!actor || !actor->GetVisibility() || !actor->GetMapper()) continue;
    auto* data = vtkPointSet::SafeDownCast(actor->GetMapper()->GetInputAsDataSet());
    if (!data || !data->GetPoints() || data->GetNumberOfPoints() == 0) continue;
    PickSource src;
    src.count = static_cast<std::size_t>(data->GetNumberOfPoints());
    // Layers store float coordinates (PointCloud, TriangleMesh): read in place; others
    // are copied.
    if (auto* xyz = vtkFloatArray::SafeDownCast(data->GetPoints()->GetData())) {
      src.xyz = xyz->GetPointer(0);
    } else {
      auto& copy = converted.emplace_back(3 * src.count);
      for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
        const double* p = data->GetPoint(i);
        for (int k = 0; k < 3; ++k)
          copy[3 * static_cast<std::size_t>(i) + k] = static_cast<float>(p[k]);
      }
      src.xyz = copy.data();
    }
    src.world_from_local = toEigen(actor->GetMatrix());
    sources.push_back(src);
  }
  const int* size = v.window->GetSize();
  const double dpr = devicePixelRatioF();
  const auto hit =
      pickNearestOnScreen(sources, pickCamera(v.renderer, size[0], size[1]), (pos.x() + 0.5) * dpr,
                          (pos.y() + 0.5) * dpr, radius_px * dpr);
  if (!hit) return std::nullopt;
  return QVector3D(static_cast<float>(hit->world.x()), static_cast<float>(hit->world.y()),
                   static_cast<float>(hit->world.z()));
}

std::optional<QPointF> Viewport::worldToWidget(const QVector3D& world) {
  syncSize();
  const int* size = vtk_->window->GetSize();
  const PickCamera pc = pickCamera(vtk_->renderer, size[0], size[1]);
  const Eigen::Vector4d c =
      pc.clip_from_world * Eigen::Vector4d(world.x(), world.y(), world.z(), 1);
  if (!(c.w() > 0.0)) return std::nullopt;
  const double dpr = devicePixelRatioF();
  return QPointF((c.x() / c.w() + 1.0) * 0.5 * size[0] / dpr,
                 (1.0 - c.y() / c.w()) * 0.5 * size[1] / dpr);
}

void Viewport::pickAtDisplay(int x, int y) {
  const double dpr = devicePixelRatioF();
  const int h = vtk_->window->GetSize()[1];
  const QPoint logical(static_cast<int>(x / dpr), static_cast<int>((h - 1 - y) / dpr));
  if (auto p = pickPoint(logical)) emit pointPicked(*p);
}

void Viewport::syncSize() {
  const double dpr = devicePixelRatioF();
  const int w = std::max(1, static_cast<int>(std::lround(width() * dpr)));
  const int h = std::max(1, static_cast<int>(std::lround(height() * dpr)));
  auto& v = *vtk_;
  if (v.window->GetSize()[0] != w || v.window->GetSize()[1] != h) {
    v.window->SetSize(w, h);
    v.interactor->SetSize(w, h);
  }
  v.window->SetDPI(static_cast<int>(std::lround(72 * dpr)));    // text scales with the screen
  for (auto& e : v.entries) e.layer->setDevicePixelRatio(dpr);  // point sizes, line widths
}

void Viewport::initializeGL() {
  auto& v = *vtk_;
  surface_ = context()->surface();
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::releaseGraphics,
          static_cast<Qt::ConnectionType>(Qt::UniqueConnection | Qt::DirectConnection));
  syncSize();
  v.window->SetMapped(1);
  v.window->SetIsCurrent(true);
  v.window->SetReadyForRendering(true);
  v.window->SetForceMaximumHardwareLineWidth(1);
  v.window->OpenGLInitContext();
  if (!v.interactor->GetInitialized()) v.interactor->Initialize();
  gl_ready_ = true;
}

void Viewport::resizeGL(int, int) {
  syncSize();
  vtk_->interactor->InvokeEvent(vtkCommand::ConfigureEvent);
}

void Viewport::paintGL() {
  if (!gl_ready_) return;
  auto& v = *vtk_;
  syncSize();
  vtkOpenGLState* state = v.window->GetState();
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);  // Qt leaves GL_LESS
  v.window->Render();
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  state->vtkglDrawBuffer(GL_COLOR_ATTACHMENT0);
  v.window->BlitDisplayFramebuffer();
  // The widget is composited by Qt: make the picture opaque.
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  state->vtkglClearColor(0.f, 0.f, 0.f, 1.f);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->Pop();
  ++frames_;
  emit frameRendered();
}

void Viewport::releaseGraphics() {
  if (!gl_ready_) return;
  gl_ready_ = false;
  // QOpenGLWidget::makeCurrent() is right here: VTK only frees its objects.
  makeCurrent();
  vtk_->window->Finalize();  // releases every renderer's and the window's GL resources
  vtk_->window->SetReadyForRendering(false);
  vtk_->window->SetMapped(0);
  doneCurrent();
}

bool Viewport::event(QEvent* e) {
  if (forwardToInteractor(vtk_->interactor, e, devicePixelRatioF(), vtk_->window->GetSize()[1])) {
    e->accept();
    // Let Qt see key presses too (shortcuts), but not as unhandled mouse events.
    if (e->type() == QEvent::KeyPress || e->type() == QEvent::KeyRelease)
      return QOpenGLWidget::event(e);
    return true;
  }
  return QOpenGLWidget::event(e);
}

}  // namespace wl::widgets
