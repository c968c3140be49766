#include "widgets/occupancy_layer.hpp"

#include <vtkActor.h>
#include <vtkCubeSource.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <utility>

#include "core/common/error.hpp"
#include "widgets/colour_map.hpp"
#include "widgets/robust_bounds.hpp"

namespace wl::widgets {
namespace {
constexpr const char* kProbabilityArray = "probability";
constexpr const char* kSourceArray = "source_rgb";
}  // namespace

OccupancyLayer::OccupancyLayer(QString name, QObject* parent)
    : Layer(std::move(name), parent),
      shown_points_(vtkSmartPointer<vtkPolyData>::New()),
      cube_(vtkSmartPointer<vtkCubeSource>::New()),
      mapper_(vtkSmartPointer<vtkGlyph3DMapper>::New()),
      actor_(vtkSmartPointer<vtkActor>::New()),
      scalar_bar_(vtkSmartPointer<vtkScalarBarActor>::New()) {
  shown_points_->SetPoints(vtkSmartPointer<vtkPoints>::New());
  // One cube glyph per shown voxel centre (GPU instancing), unscaled, coloured by P.
  mapper_->SetInputData(shown_points_);
  mapper_->SetSourceConnection(cube_->GetOutputPort());
  mapper_->ScalingOff();
  mapper_->OrientOff();
  mapper_->SetScalarModeToUsePointFieldData();
  mapper_->SelectColorArray(kProbabilityArray);
  mapper_->SetColorModeToMapScalars();
  mapper_->ScalarVisibilityOn();
  // Blue low, red high; setVoxels() sets the range to the voxels' own.
  lut_ = makeLookupTable(ColourMap::CoolWarm, colour_range_.first, colour_range_.second);
  mapper_->SetLookupTable(lut_);
  mapper_->UseLookupTableScalarRangeOn();
  actor_->SetMapper(mapper_);
  actor_->GetProperty()->SetAmbient(0.35);
  actor_->GetProperty()->SetDiffuse(0.75);

  scalar_bar_->SetLookupTable(lut_);
  scalar_bar_->SetTitle(qPrintable(tr("P(occupied)")));
  scalar_bar_->SetNumberOfLabels(5);
  scalar_bar_->SetPosition(0.02, 0.1);
  scalar_bar_->SetWidth(0.08);
  scalar_bar_->SetHeight(0.8);
  scalar_bar_->SetMaximumWidthInPixels(90);
  scalar_bar_->SetMaximumHeightInPixels(400);  // like the cloud layer's bar
  scalar_bar_->GetTitleTextProperty()->SetFontSize(14);
  scalar_bar_->GetLabelTextProperty()->SetFontSize(12);
  scalar_bar_->UnconstrainedFontSizeOn();
  addSceneProp(actor_);
  addOverlayProp(scalar_bar_);
  applyVisibility();
}

OccupancyLayer::~OccupancyLayer() = default;

void OccupancyLayer::setVoxels(const PointCloud& centres, const std::vector<float>& probability,
                               double voxel_size_m) {
  if (centres.size() != probability.size())
    throw Error("occupancy layer: " + std::to_string(centres.size()) + " voxel centres but " +
                std::to_string(probability.size()) + " probabilities");
  if (!(voxel_size_m > 0)) throw Error("occupancy layer: voxel size must be positive");
  centres_ = centres.points;
  probability_ = probability;
  source_ = centres.source;
  bounds_ = Bounds3f{};
  const float half = static_cast<float>(voxel_size_m / 2);
  for (const auto& c : centres_) {
    bounds_.extend(c - Eigen::Vector3f::Constant(half));
    bounds_.extend(c + Eigen::Vector3f::Constant(half));
  }
  if (probability_.empty()) {
    colour_range_ = {0.0, 1.0};
  } else {
    const auto [lo, hi] = std::minmax_element(probability_.begin(), probability_.end());
    // A one-value set still needs a non-empty range (it maps to blue).
    colour_range_ = {*lo, std::max<double>(*hi, *lo + 0.01)};
  }
  lut_->SetTableRange(colour_range_.first, colour_range_.second);
  framing_ = robustBounds(centres_);
  if (framing_.valid()) {
    framing_.min -= Eigen::Vector3f::Constant(half);
    framing_.max += Eigen::Vector3f::Constant(half);
  }
  cube_->SetXLength(voxel_size_m);
  cube_->SetYLength(voxel_size_m);
  cube_->SetZLength(voxel_size_m);
  refilter();
}

void OccupancyLayer::setThreshold(double p) {
  p = std::clamp(p, 0.0, 1.0);
  if (p == threshold_) return;
  threshold_ = p;
  refilter();
}

void OccupancyLayer::refilter() {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  auto prob = vtkSmartPointer<vtkFloatArray>::New();
  prob->SetName(kProbabilityArray);
  const auto t = static_cast<float>(threshold_);
  // OctoMap's isNodeOccupied: P >= threshold.
  const bool by_source = effectiveColouring() == OccupancyColouring::Source;
  auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
  rgb->SetName(kSourceArray);
  rgb->SetNumberOfComponents(3);
  for (std::size_t i = 0; i < centres_.size(); ++i) {
    if (probability_[i] < t) continue;
    points->InsertNextPoint(centres_[i].x(), centres_[i].y(), centres_[i].z());
    prob->InsertNextValue(probability_[i]);
    if (by_source) rgb->InsertNextTypedTuple(sourceRgb(source_[i]).data());
  }
  auto fresh = vtkSmartPointer<vtkPolyData>::New();
  fresh->SetPoints(points);
  fresh->GetPointData()->AddArray(prob);
  if (by_source) fresh->GetPointData()->AddArray(rgb);
  mapper_->SelectColorArray(by_source ? kSourceArray : kProbabilityArray);
  if (by_source)
    mapper_->SetColorModeToDirectScalars();
  else
    mapper_->SetColorModeToMapScalars();
  shown_points_->ShallowCopy(fresh);
  shown_points_->Modified();
  shown_ = static_cast<std::size_t>(points->GetNumberOfPoints());
  applyVisibility();
  emit changed();
}

OccupancyColouring OccupancyLayer::effectiveColouring() const {
  if (colouring_ == OccupancyColouring::Source && source_.size() != centres_.size())
    return OccupancyColouring::Probability;
  return colouring_;
}

void OccupancyLayer::setColouring(OccupancyColouring c) {
  if (c == colouring_) return;
  colouring_ = c;
  refilter();
}

void OccupancyLayer::setScalarBarVisible(bool visible) {
  scalar_bar_wanted_ = visible;
  applyVisibility();
  emit changed();
}

std::optional<Bounds3f> OccupancyLayer::bounds() const {
  if (centres_.empty() || !bounds_.valid()) return std::nullopt;
  return bounds_;
}

std::optional<Bounds3f> OccupancyLayer::framingBounds() const {
  if (centres_.empty() || !framing_.valid()) return std::nullopt;
  return framing_;
}

void OccupancyLayer::applyVisibility() {
  actor_->SetVisibility(isVisible() && shown_ > 0);
  scalar_bar_->SetVisibility(isVisible() && scalar_bar_wanted_ && shown_ > 0 &&
                             effectiveColouring() == OccupancyColouring::Probability);
}

}  // namespace wl::widgets
