#pragma once
// The Measure tool: while it is on (Measure > Measure, the toolbar's toggle, key M), a
// click in the 3-D view (a press and release less than a few pixels apart; a drag still
// turns the camera) picks the shown point nearest to it (Viewport::pickShownPoint) and
// adds it to the measurement under way; the kind chosen (Point, Distance, Polyline)
// decides when it is complete: a point after one click, a distance after two, a polyline
// on a double-click or Enter. The finished measurement goes to the MeasurementModel (one
// undo step). Esc drops the points picked so far, or turns the tool off when there are
// none. A click that hits nothing says so in the status bar and adds nothing.
#include <Eigen/Core>
#include <QObject>
#include <QPoint>
#include <vector>

#include "app/gui/measurements.hpp"

class QAction;
class QActionGroup;

namespace wl::widgets {
class MeasurementOverlay;
class Viewport;
}  // namespace wl::widgets

namespace wl::gui {

class MeasureTool : public QObject {
  Q_OBJECT
 public:
  MeasureTool(widgets::Viewport* viewport, widgets::MeasurementOverlay* overlay,
              MeasurementModel* model, QObject* parent = nullptr);

  // The checkable Measure action (key M) and the kinds, one checked (Distance at first).
  QAction* toggleAction() const { return toggle_; }
  QList<QAction*> kindActions() const;
  bool isActive() const;
  Measurement::Kind kind() const { return kind_; }
  void setKind(Measurement::Kind kind);
  const std::vector<Eigen::Vector3d>& pending() const { return pending_; }

  // What a click at pos (logical viewport pixels) does; public so that keys and tests
  // reach the same code as the mouse.
  void clickAt(const QPoint& pos);
  // Ends a polyline (double-click, Enter).
  void finish();
  // Drops the points picked so far.
  void cancel();

 signals:
  void statusMessage(const QString& text);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void commit();
  void showPending();
  QString hint() const;

  widgets::Viewport* viewport_;
  widgets::MeasurementOverlay* overlay_;
  MeasurementModel* model_;
  QAction* toggle_;
  QActionGroup* kinds_;
  Measurement::Kind kind_ = Measurement::Kind::Distance;
  std::vector<Eigen::Vector3d> pending_;
  QPoint press_pos_;
  bool pressed_ = false;
};

}  // namespace wl::gui
