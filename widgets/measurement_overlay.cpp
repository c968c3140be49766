#include "widgets/measurement_overlay.hpp"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "widgets/viewport.hpp"

namespace wl::widgets {
namespace {

// Markers (one vertex per point) and the segments between consecutive points.
void fill(vtkPolyData* poly, const std::vector<const std::vector<Eigen::Vector3d>*>& chains) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (const auto* chain : chains) {
    const vtkIdType first = points->GetNumberOfPoints();
    for (const Eigen::Vector3d& p : *chain) {
      const vtkIdType id = points->InsertNextPoint(p.x(), p.y(), p.z());
      verts->InsertNextCell(1, &id);
    }
    if (chain->size() >= 2) {
      lines->InsertNextCell(static_cast<vtkIdType>(chain->size()));
      for (std::size_t i = 0; i < chain->size(); ++i)
        lines->InsertCellPoint(first + static_cast<vtkIdType>(i));
    }
  }
  poly->SetPoints(points);
  poly->SetVerts(verts);
  poly->SetLines(lines);
  poly->Modified();
}

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* poly, double r, double g, double b, float point_px,
                                   float line_px) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  mapper->ScalarVisibilityOff();
  // Drawn over the surface they lie on (the picked points are points of that surface).
  mapper->SetResolveCoincidentTopologyToPolygonOffset();
  mapper->SetRelativeCoincidentTopologyLineOffsetParameters(0, -66000);
  mapper->SetRelativeCoincidentTopologyPointOffsetParameter(-66000);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetPointSize(point_px);
  actor->GetProperty()->SetLineWidth(line_px);
  actor->GetProperty()->SetRenderPointsAsSpheres(true);
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  return actor;
}

}  // namespace

MeasurementOverlay::MeasurementOverlay(Viewport* viewport)
    : QObject(viewport),
      viewport_(viewport),
      renderer_(viewport->renderer()),
      shapes_poly_(vtkSmartPointer<vtkPolyData>::New()),
      highlight_poly_(vtkSmartPointer<vtkPolyData>::New()),
      pending_poly_(vtkSmartPointer<vtkPolyData>::New()) {
  shapes_actor_ = actorFor(shapes_poly_, 0.30, 0.95, 1.00, 9.f, 2.f);
  highlight_actor_ = actorFor(highlight_poly_, 1.00, 0.90, 0.10, 13.f, 4.f);
  pending_actor_ = actorFor(pending_poly_, 1.00, 0.55, 0.10, 11.f, 2.f);
  for (vtkActor* a : {shapes_actor_.Get(), highlight_actor_.Get(), pending_actor_.Get()})
    renderer_->AddViewProp(a);
  rebuild();
}

MeasurementOverlay::~MeasurementOverlay() {
  for (vtkActor* a : {shapes_actor_.Get(), highlight_actor_.Get(), pending_actor_.Get()})
    renderer_->RemoveViewProp(a);
  for (auto& l : labels_) renderer_->RemoveViewProp(l);
}

void MeasurementOverlay::setShapes(std::vector<Shape> shapes) {
  shapes_ = std::move(shapes);
  if (highlighted_ >= static_cast<int>(shapes_.size())) highlighted_ = -1;
  rebuild();
}

void MeasurementOverlay::setHighlighted(int index) {
  highlighted_ = index >= 0 && index < static_cast<int>(shapes_.size()) ? index : -1;
  rebuild();
}

void MeasurementOverlay::setPending(const std::vector<Eigen::Vector3d>& points) {
  pending_count_ = points.size();
  fill(pending_poly_, {&points});
  viewport_->update();
}

void MeasurementOverlay::rebuild() {
  std::vector<const std::vector<Eigen::Vector3d>*> all;
  for (const Shape& s : shapes_) all.push_back(&s.points);
  fill(shapes_poly_, all);
  if (highlighted_ >= 0)
    fill(highlight_poly_, {&shapes_[static_cast<std::size_t>(highlighted_)].points});
  else
    fill(highlight_poly_, {});
  // One label per shape: reuse the text actors there are, add or remove the difference.
  while (labels_.size() > shapes_.size()) {
    renderer_->RemoveViewProp(labels_.back());
    labels_.pop_back();
  }
  while (labels_.size() < shapes_.size()) {
    auto t = vtkSmartPointer<vtkTextActor>::New();
    t->GetPositionCoordinate()->SetCoordinateSystemToWorld();
    t->GetTextProperty()->SetFontSize(14);
    t->GetTextProperty()->SetBold(true);
    t->GetTextProperty()->SetShadow(true);
    t->GetTextProperty()->SetJustificationToLeft();
    t->GetTextProperty()->SetVerticalJustificationToBottom();
    t->PickableOff();
    renderer_->AddViewProp(t);
    labels_.push_back(t);
  }
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    const Shape& s = shapes_[i];
    vtkTextActor* t = labels_[i];
    t->SetInput(s.label.toUtf8().constData());
    if (s.points.empty()) {
      t->SetVisibility(false);
      continue;
    }
    // A distance's label at its middle, a point's and a polyline's at its last point.
    const Eigen::Vector3d at =
        s.points.size() == 2 ? 0.5 * (s.points[0] + s.points[1]) : s.points.back();
    t->GetPositionCoordinate()->SetValue(at.x(), at.y(), at.z());
    t->SetVisibility(true);
    const bool hi = static_cast<int>(i) == highlighted_;
    t->GetTextProperty()->SetColor(hi ? 1.0 : 0.85, hi ? 0.9 : 0.97, hi ? 0.1 : 1.0);
  }
  viewport_->update();
}

}  // namespace wl::widgets
