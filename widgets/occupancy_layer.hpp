#pragma once
// An occupancy grid (seed paper Fig. 18) drawn as voxel cubes coloured by P(occupied),
// blue low to red high (the CoolWarm map), with a scalar bar. The colour range is the
// range of the probabilities the layer was given (an export at threshold 0.5 holds
// 0.5 .. clamp_max): the least likely voxel is blue, the most likely red. Over [0, 1]
// every occupied voxel (P >= 0.5) would be grey to red and none blue. The range is fixed
// by setVoxels(), so a voxel keeps its colour while the threshold moves. The layer holds
// every voxel it was given with its probability; the occupied threshold only re-filters
// which of them are drawn, so moving the threshold never re-runs the fusion
// (docs/occupancy_and_meshes.md, docs/architecture.md "Data flow"). Coloured by source
// instead (setColouring), a voxel is blue when only the LiDAR's evidence made it occupied,
// red for only the sonar's, amber for both (sourceRgb; occupancy.ply's `source`): the band
// at the waterline where the two grids meet (Fig. 18 of the seed paper).
#include <vtkSmartPointer.h>

#include <utility>
#include <vector>

#include "core/geometry/point_cloud.hpp"
#include "widgets/layer.hpp"

class vtkActor;
class vtkCubeSource;
class vtkGlyph3DMapper;
class vtkLookupTable;
class vtkPolyData;
class vtkScalarBarActor;

namespace wl::widgets {

enum class OccupancyColouring { Probability, Source };

class OccupancyLayer : public Layer {
  Q_OBJECT
 public:
  explicit OccupancyLayer(QString name, QObject* parent = nullptr);
  ~OccupancyLayer() override;

  // centres: voxel centres (metres), with the VoxelSource of each in centres.source when
  // known; probability: P(occupied) per centre in [0, 1].
  // Throws wl::Error when the sizes differ or voxel_size_m is not positive.
  void setVoxels(const PointCloud& centres, const std::vector<float>& probability,
                 double voxel_size_m);
  std::size_t voxelCount() const { return probability_.size(); }
  // Voxels drawn: P >= threshold.
  std::size_t shownVoxelCount() const { return shown_; }

  // Occupied-probability threshold in [0, 1]; re-filters the voxels already given.
  void setThreshold(double p);
  double threshold() const { return threshold_; }
  void setScalarBarVisible(bool visible);
  // Source falls back to Probability for voxels without sources (effectiveColouring).
  void setColouring(OccupancyColouring c);
  OccupancyColouring colouring() const { return colouring_; }
  OccupancyColouring effectiveColouring() const;
  // Probabilities mapped to the ends of the colour map (blue, red): min and max of the
  // voxels given ([0, 1] when empty; a one-value set spans [p, p + 0.01]).
  std::pair<double, double> colourRange() const { return colour_range_; }

  std::optional<Bounds3f> bounds() const override;
  // The box of nearly all voxels (robustBounds): isolated water returns do not count.
  std::optional<Bounds3f> framingBounds() const override;

 protected:
  void applyVisibility() override;

 private:
  void refilter();

  std::vector<Eigen::Vector3f> centres_;
  std::vector<float> probability_;
  std::vector<std::uint8_t> source_;  // empty: unknown
  OccupancyColouring colouring_ = OccupancyColouring::Probability;
  vtkSmartPointer<vtkPolyData> shown_points_;
  vtkSmartPointer<vtkCubeSource> cube_;
  vtkSmartPointer<vtkGlyph3DMapper> mapper_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkScalarBarActor> scalar_bar_;
  vtkSmartPointer<vtkLookupTable> lut_;
  std::pair<double, double> colour_range_{0.0, 1.0};
  double threshold_ = 0.5;
  std::size_t shown_ = 0;
  bool scalar_bar_wanted_ = true;
  Bounds3f bounds_;
  Bounds3f framing_;
};

}  // namespace wl::widgets
