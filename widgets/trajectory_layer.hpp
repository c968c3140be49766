#pragma once
// A sensor trajectory drawn as a polyline through the pose positions, with a marker at
// every pose whose registration was rejected (red), one at the current pose (yellow), and
// the stretches where the track was lost drawn over in red (report.json
// track.lost_intervals: the straight line across each gap is no measured path).
// Marker radius follows the trajectory's extent unless set explicitly.
#include <vtkSmartPointer.h>

#include <vector>

#include "core/geometry/pose.hpp"
#include "widgets/layer.hpp"

class vtkActor;
class vtkPolyData;
class vtkSphereSource;

namespace wl::widgets {

class TrajectoryLayer : public Layer {
  Q_OBJECT
 public:
  explicit TrajectoryLayer(QString name, QObject* parent = nullptr);
  ~TrajectoryLayer() override;

  // rejected: indices into trajectory of poses to mark as rejected (out-of-range ignored).
  void setTrajectory(const Trajectory& trajectory, const std::vector<std::size_t>& rejected = {});
  std::size_t poseCount() const { return pose_count_; }
  std::size_t rejectedCount() const { return rejected_count_; }
  // Time intervals [start_s, end_s] where the track was lost; each is drawn from the last
  // pose before it to the first pose after it. Call after setTrajectory.
  void setLostIntervals(const std::vector<std::pair<double, double>>& intervals);
  std::size_t lostCount() const { return lost_count_; }
  // Highlights one pose (-1: none).
  void setCurrentIndex(int index);
  void setMarkerRadius(double radius_m);  // <= 0: automatic (1 % of the extent)
  void setLineWidth(double pixels);

  std::optional<Bounds3f> bounds() const override;

 protected:
  void applyVisibility() override;
  void applyPixelSizes() override;

 private:
  void updateMarkers();

  vtkSmartPointer<vtkPolyData> line_;
  vtkSmartPointer<vtkActor> line_actor_;
  vtkSmartPointer<vtkPolyData> rejected_points_;
  vtkSmartPointer<vtkSphereSource> rejected_sphere_;
  vtkSmartPointer<vtkActor> rejected_actor_;
  vtkSmartPointer<vtkPolyData> lost_;
  vtkSmartPointer<vtkActor> lost_actor_;
  vtkSmartPointer<vtkSphereSource> current_sphere_;
  vtkSmartPointer<vtkActor> current_actor_;
  std::vector<Eigen::Vector3f> positions_;
  std::vector<double> times_;
  std::size_t pose_count_ = 0, rejected_count_ = 0, lost_count_ = 0;
  int current_ = -1;
  double marker_radius_m_ = 0.0;
  double line_width_px_ = 2.0;
  Bounds3f bounds_;
};

}  // namespace wl::widgets
