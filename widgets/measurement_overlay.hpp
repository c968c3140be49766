#pragma once
// What the Measure tool draws in a Viewport: each measurement's points as markers, the
// segments between them as lines, a label with its name and value beside its last point;
// the selected measurement highlighted (yellow, thicker); the points picked so far of the
// one being measured (orange, with its segments). Labels are 2-D text at world positions,
// so they stay readable and on top; their number changes with the measurements, so the
// overlay adds its props to the viewport's renderer itself rather than being a Layer
// (whose props are fixed), and it never takes part in picking or framing.
#include <vtkSmartPointer.h>

#include <Eigen/Core>
#include <QObject>
#include <QString>
#include <vector>

class vtkActor;
class vtkPolyData;
class vtkRenderer;
class vtkTextActor;

namespace wl::widgets {

class Viewport;

class MeasurementOverlay : public QObject {
  Q_OBJECT
 public:
  struct Shape {
    std::vector<Eigen::Vector3d> points;
    QString label;
  };
  explicit MeasurementOverlay(Viewport* viewport);
  ~MeasurementOverlay() override;

  void setShapes(std::vector<Shape> shapes);
  // -1: none.
  void setHighlighted(int index);
  void setPending(const std::vector<Eigen::Vector3d>& points);

  int labelCount() const { return static_cast<int>(labels_.size()); }
  const std::vector<Shape>& shapes() const { return shapes_; }
  int highlighted() const { return highlighted_; }
  std::size_t pendingCount() const { return pending_count_; }

 private:
  void rebuild();

  Viewport* viewport_;
  vtkSmartPointer<vtkRenderer> renderer_;  // held: the overlay may outlive the viewport's VTK
  vtkSmartPointer<vtkPolyData> shapes_poly_, highlight_poly_, pending_poly_;
  vtkSmartPointer<vtkActor> shapes_actor_, highlight_actor_, pending_actor_;
  std::vector<vtkSmartPointer<vtkTextActor>> labels_;
  std::vector<Shape> shapes_;
  int highlighted_ = -1;
  std::size_t pending_count_ = 0;
};

}  // namespace wl::widgets
