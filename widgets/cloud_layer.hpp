#pragma once
// A point cloud drawn as vertices, coloured by height (z), by intensity (through a named
// colour map with a scalar bar), by source (LiDAR blue, sonar red: sourceRgb) or in one
// colour. Point size in screen pixels.
#include <vtkActor.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>

#include <QColor>

#include "core/geometry/point_cloud.hpp"
#include "widgets/colour_map.hpp"
#include "widgets/layer.hpp"

class vtkPolyData;
class vtkPolyDataMapper;

namespace wl::widgets {

enum class CloudColouring { Height, Intensity, Uniform, Source };

class CloudLayer : public Layer {
  Q_OBJECT
 public:
  explicit CloudLayer(QString name, QObject* parent = nullptr);
  ~CloudLayer() override;

  // Copies the points (and intensity and source, when present) into VTK arrays.
  void setCloud(const PointCloud& cloud);
  // Moves the points in place (the VTK arrays are rewritten, not rebuilt) when there are as
  // many as shown, else shows them as a new cloud without intensity or source: the fast path
  // of live re-projection. NaN points are not drawn. Bounds follow; the framing box does not.
  void setPoints(const std::vector<Eigen::Vector3f>& points);
  std::size_t pointCount() const { return point_count_; }
  // Point i as drawn (map frame).
  Eigen::Vector3f pointAt(std::size_t i) const;
  bool hasIntensity() const { return has_intensity_; }
  bool hasSource() const { return has_source_; }

  void setColouring(CloudColouring c);
  CloudColouring colouring() const { return colouring_; }
  // The colouring actually drawn: Intensity and Source fall back to Uniform for clouds
  // without that channel.
  CloudColouring effectiveColouring() const;
  void setColourMap(ColourMap map);
  ColourMap colourMap() const { return map_; }
  void setUniformColour(const QColor& c);
  void setPointSize(double pixels);  // logical pixels (scaled by the device pixel ratio)
  double pointSize() const { return point_size_px_; }
  void setScalarBarVisible(bool visible);

  // Range of the scalar mapped to the colour map: height min..max, or the 1st..99th
  // intensity percentile (real intensities have a few very bright returns).
  std::pair<double, double> scalarRange() const;

  std::optional<Bounds3f> bounds() const override;
  // The box of nearly all points (robustBounds): isolated water returns do not count.
  std::optional<Bounds3f> framingBounds() const override;
  vtkActor* actor() const { return actor_; }
  vtkActor* pickActor() const override { return actor_; }
  vtkScalarBarActor* scalarBar() const { return scalar_bar_; }

 protected:
  void applyVisibility() override;
  void applyPixelSizes() override;

 private:
  void updateColouring();

  vtkSmartPointer<vtkPolyData> poly_;
  vtkSmartPointer<vtkPolyDataMapper> mapper_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkScalarBarActor> scalar_bar_;
  CloudColouring colouring_ = CloudColouring::Height;
  ColourMap map_ = ColourMap::Viridis;
  QColor uniform_colour_{220, 220, 220};
  double point_size_px_ = 2.0;
  bool scalar_bar_wanted_ = true;
  bool has_intensity_ = false;
  bool has_source_ = false;
  std::size_t point_count_ = 0;
  Bounds3f bounds_;
  Bounds3f framing_;
  std::pair<double, double> height_range_{0.0, 1.0};
  std::pair<double, double> intensity_range_{0.0, 1.0};
};

}  // namespace wl::widgets
