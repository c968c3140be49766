#include "widgets/trajectory_layer.hpp"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyLine.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <utility>

namespace wl::widgets {

TrajectoryLayer::TrajectoryLayer(QString name, QObject* parent)
    : Layer(std::move(name), parent),
      line_(vtkSmartPointer<vtkPolyData>::New()),
      line_actor_(vtkSmartPointer<vtkActor>::New()),
      rejected_points_(vtkSmartPointer<vtkPolyData>::New()),
      rejected_sphere_(vtkSmartPointer<vtkSphereSource>::New()),
      rejected_actor_(vtkSmartPointer<vtkActor>::New()),
      lost_(vtkSmartPointer<vtkPolyData>::New()),
      lost_actor_(vtkSmartPointer<vtkActor>::New()),
      current_sphere_(vtkSmartPointer<vtkSphereSource>::New()),
      current_actor_(vtkSmartPointer<vtkActor>::New()) {
  line_->SetPoints(vtkSmartPointer<vtkPoints>::New());
  auto line_mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  line_mapper->SetInputData(line_);
  line_actor_->SetMapper(line_mapper);
  line_actor_->GetProperty()->SetColor(1.0, 0.55, 0.1);
  line_actor_->GetProperty()->SetLineWidth(2.0f);
  line_actor_->GetProperty()->SetLighting(false);

  rejected_points_->SetPoints(vtkSmartPointer<vtkPoints>::New());
  rejected_sphere_->SetThetaResolution(12);
  rejected_sphere_->SetPhiResolution(8);
  auto glyphs = vtkSmartPointer<vtkGlyph3DMapper>::New();
  glyphs->SetInputData(rejected_points_);
  glyphs->SetSourceConnection(rejected_sphere_->GetOutputPort());
  glyphs->ScalingOff();
  rejected_actor_->SetMapper(glyphs);
  rejected_actor_->GetProperty()->SetColor(0.9, 0.1, 0.1);

  lost_->SetPoints(vtkSmartPointer<vtkPoints>::New());
  auto lost_mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  lost_mapper->SetInputData(lost_);
  lost_actor_->SetMapper(lost_mapper);
  lost_actor_->GetProperty()->SetColor(0.95, 0.05, 0.05);
  lost_actor_->GetProperty()->SetLineWidth(4.0f);
  lost_actor_->GetProperty()->SetLighting(false);

  current_sphere_->SetThetaResolution(16);
  current_sphere_->SetPhiResolution(12);
  auto current_mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  current_mapper->SetInputConnection(current_sphere_->GetOutputPort());
  current_actor_->SetMapper(current_mapper);
  current_actor_->GetProperty()->SetColor(1.0, 0.9, 0.1);
  current_actor_->SetVisibility(false);

  addSceneProp(line_actor_);
  addSceneProp(rejected_actor_);
  addSceneProp(lost_actor_);
  addSceneProp(current_actor_);
}

TrajectoryLayer::~TrajectoryLayer() = default;

void TrajectoryLayer::setTrajectory(const Trajectory& trajectory,
                                    const std::vector<std::size_t>& rejected) {
  positions_.clear();
  times_.clear();
  bounds_ = Bounds3f{};
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto polyline = vtkSmartPointer<vtkPolyLine>::New();
  polyline->GetPointIds()->SetNumberOfIds(static_cast<vtkIdType>(trajectory.size()));
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const Eigen::Vector3f p = trajectory[i].pose.translation().cast<float>();
    positions_.push_back(p);
    times_.push_back(trajectory[i].t);
    bounds_.extend(p);
    points->InsertNextPoint(p.x(), p.y(), p.z());
    polyline->GetPointIds()->SetId(static_cast<vtkIdType>(i), static_cast<vtkIdType>(i));
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  if (trajectory.size() >= 2) cells->InsertNextCell(polyline);
  line_->SetPoints(points);
  line_->SetLines(cells);
  line_->Modified();

  auto marks = vtkSmartPointer<vtkPoints>::New();
  rejected_count_ = 0;
  for (std::size_t i : rejected) {
    if (i >= positions_.size()) continue;
    marks->InsertNextPoint(positions_[i].x(), positions_[i].y(), positions_[i].z());
    ++rejected_count_;
  }
  rejected_points_->SetPoints(marks);
  rejected_points_->Modified();
  pose_count_ = trajectory.size();
  if (current_ >= static_cast<int>(pose_count_)) current_ = -1;
  setLostIntervals({});
}

void TrajectoryLayer::setLostIntervals(const std::vector<std::pair<double, double>>& intervals) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  lost_count_ = 0;
  for (const auto& [start, end] : intervals) {
    if (positions_.empty() || !(end >= start)) continue;
    // The last pose at or before the start and the first at or after the end.
    const auto after = std::lower_bound(times_.begin(), times_.end(), end);
    const auto upto = std::upper_bound(times_.begin(), times_.end(), start);
    ++lost_count_;
    if (upto == times_.begin() || after == times_.end()) continue;  // at an end: nothing to draw
    const std::size_t a = static_cast<std::size_t>(upto - times_.begin()) - 1;
    const std::size_t b = static_cast<std::size_t>(after - times_.begin());
    const vtkIdType ia =
        points->InsertNextPoint(positions_[a].x(), positions_[a].y(), positions_[a].z());
    const vtkIdType ib =
        points->InsertNextPoint(positions_[b].x(), positions_[b].y(), positions_[b].z());
    const vtkIdType ids[2] = {ia, ib};
    cells->InsertNextCell(2, ids);
  }
  lost_->SetPoints(points);
  lost_->SetLines(cells);
  lost_->Modified();
  updateMarkers();
  emit changed();
}

void TrajectoryLayer::setCurrentIndex(int index) {
  current_ = index;
  updateMarkers();
  emit changed();
}

void TrajectoryLayer::setMarkerRadius(double radius_m) {
  marker_radius_m_ = radius_m;
  updateMarkers();
  emit changed();
}

void TrajectoryLayer::setLineWidth(double pixels) {
  line_width_px_ = pixels;
  applyPixelSizes();
  emit changed();
}

void TrajectoryLayer::applyPixelSizes() {
  line_actor_->GetProperty()->SetLineWidth(static_cast<float>(line_width_px_ * devicePixelRatio()));
  lost_actor_->GetProperty()->SetLineWidth(
      static_cast<float>(2.0 * line_width_px_ * devicePixelRatio()));
}

std::optional<Bounds3f> TrajectoryLayer::bounds() const {
  if (positions_.empty()) return std::nullopt;
  return bounds_;
}

void TrajectoryLayer::applyVisibility() {
  Layer::applyVisibility();
  updateMarkers();  // the current-pose marker stays hidden when there is none
}

void TrajectoryLayer::updateMarkers() {
  double r = marker_radius_m_;
  if (r <= 0.0) r = std::max(0.01 * static_cast<double>(bounds_.size().norm()), 0.02);
  rejected_sphere_->SetRadius(r);
  current_sphere_->SetRadius(1.5 * r);
  const bool has_current = current_ >= 0 && current_ < static_cast<int>(positions_.size());
  if (has_current) {
    const auto& p = positions_[static_cast<std::size_t>(current_)];
    current_sphere_->SetCenter(p.x(), p.y(), p.z());
  }
  current_actor_->SetVisibility(isVisible() && has_current);
}

}  // namespace wl::widgets
