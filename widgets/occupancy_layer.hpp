#pragma once
// An occupancy grid (seed paper Fig. 18) drawn as voxel cubes coloured by P(occupied),
// blue low to red high (the CoolWarm map), with a scalar bar. The layer holds every voxel
// it was given with its probability; the occupied threshold only re-filters which of them
// are drawn (vtkThreshold on the probability array), so moving the threshold never re-runs
// the fusion (issue 5, ARCHITECTURE.md "Data flow").
#include <vector>
#include <vtkSmartPointer.h>

#include "core/geometry/point_cloud.hpp"
#include "widgets/layer.hpp"

class vtkActor;
class vtkCubeSource;
class vtkGlyph3DMapper;
class vtkPolyData;
class vtkScalarBarActor;

namespace wl::widgets {

class OccupancyLayer : public Layer {
  Q_OBJECT
 public:
  explicit OccupancyLayer(QString name, QObject* parent = nullptr);
  ~OccupancyLayer() override;

  // centres: voxel centres (metres); probability: P(occupied) per centre in [0, 1].
  // Throws wl::Error when the sizes differ or voxel_size_m is not positive.
  void setVoxels(const PointCloud& centres, const std::vector<float>& probability, double voxel_size_m);
  std::size_t voxelCount() const { return probability_.size(); }
  // Voxels drawn: P >= threshold.
  std::size_t shownVoxelCount() const { return shown_; }

  // Occupied-probability threshold in [0, 1]; re-filters the voxels already given.
  void setThreshold(double p);
  double threshold() const { return threshold_; }
  void setScalarBarVisible(bool visible);

  std::optional<Bounds3f> bounds() const override;

 protected:
  void applyVisibility() override;

 private:
  void refilter();

  std::vector<Eigen::Vector3f> centres_;
  std::vector<float> probability_;
  vtkSmartPointer<vtkPolyData> shown_points_;
  vtkSmartPointer<vtkCubeSource> cube_;
  vtkSmartPointer<vtkGlyph3DMapper> mapper_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkScalarBarActor> scalar_bar_;
  double threshold_ = 0.5;
  std::size_t shown_ = 0;
  bool scalar_bar_wanted_ = true;
  Bounds3f bounds_;
};

}  // namespace wl::widgets
