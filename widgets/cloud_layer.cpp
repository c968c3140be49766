#include "widgets/cloud_layer.hpp"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <utility>

#include "widgets/robust_bounds.hpp"

namespace wl::widgets {
namespace {

constexpr const char* kHeightArray = "height_m";
constexpr const char* kIntensityArray = "intensity";
constexpr const char* kSourceArray = "source_rgb";

// Value at quantile q (0..1) of v, by partial sort of a copy.
double quantile(std::vector<float> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

CloudLayer::CloudLayer(QString name, QObject* parent)
    : Layer(std::move(name), parent),
      poly_(vtkSmartPointer<vtkPolyData>::New()),
      mapper_(vtkSmartPointer<vtkPolyDataMapper>::New()),
      actor_(vtkSmartPointer<vtkActor>::New()),
      scalar_bar_(vtkSmartPointer<vtkScalarBarActor>::New()) {
  poly_->SetPoints(vtkSmartPointer<vtkPoints>::New());
  poly_->SetVerts(vtkSmartPointer<vtkCellArray>::New());
  mapper_->SetInputData(poly_);
  mapper_->SetScalarModeToUsePointFieldData();
  mapper_->SetColorModeToMapScalars();
  actor_->SetMapper(mapper_);
  actor_->GetProperty()->SetPointSize(static_cast<float>(point_size_px_));
  actor_->GetProperty()->SetLighting(false);
  actor_->PickableOn();

  scalar_bar_->SetNumberOfLabels(5);
  scalar_bar_->SetMaximumWidthInPixels(90);
  scalar_bar_->SetMaximumHeightInPixels(400);
  scalar_bar_->SetPosition(0.90, 0.1);
  scalar_bar_->SetWidth(0.08);
  scalar_bar_->SetHeight(0.8);
  scalar_bar_->GetTitleTextProperty()->SetFontSize(14);
  scalar_bar_->GetLabelTextProperty()->SetFontSize(12);
  scalar_bar_->UnconstrainedFontSizeOn();
  addSceneProp(actor_);
  addOverlayProp(scalar_bar_);
  updateColouring();
}

CloudLayer::~CloudLayer() = default;

void CloudLayer::setCloud(const PointCloud& cloud) {
  cloud.checkConsistent();
  const auto n = static_cast<vtkIdType>(cloud.size());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  auto height = vtkSmartPointer<vtkFloatArray>::New();
  height->SetName(kHeightArray);
  height->SetNumberOfValues(n);
  std::vector<float> zs(cloud.size());
  bounds_ = Bounds3f{};
  for (vtkIdType i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = cloud.points[static_cast<std::size_t>(i)];
    points->SetPoint(i, p.x(), p.y(), p.z());
    height->SetValue(i, p.z());
    zs[static_cast<std::size_t>(i)] = p.z();
    if (p.allFinite()) bounds_.extend(p);
  }
  // One vertex cell per point: offsets 0..n, connectivity 0..n-1.
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i <= n; ++i) offsets->SetValue(i, i);
  for (vtkIdType i = 0; i < n; ++i) connectivity->SetValue(i, i);
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  verts->SetData(offsets, connectivity);

  auto fresh = vtkSmartPointer<vtkPolyData>::New();
  fresh->SetPoints(points);
  fresh->SetVerts(verts);
  fresh->GetPointData()->AddArray(height);
  has_intensity_ = cloud.hasIntensity();
  if (has_intensity_) {
    auto intensity = vtkSmartPointer<vtkFloatArray>::New();
    intensity->SetName(kIntensityArray);
    intensity->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i)
      intensity->SetValue(i, cloud.intensity[static_cast<std::size_t>(i)]);
    fresh->GetPointData()->AddArray(intensity);
    intensity_range_ = {quantile(cloud.intensity, 0.01), quantile(cloud.intensity, 0.99)};
  }
  has_source_ = cloud.hasSource();
  if (has_source_) {
    auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
    rgb->SetName(kSourceArray);
    rgb->SetNumberOfComponents(3);
    rgb->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
      rgb->SetTypedTuple(i, sourceRgb(cloud.source[static_cast<std::size_t>(i)]).data());
    fresh->GetPointData()->AddArray(rgb);
  }
  if (bounds_.valid()) height_range_ = {bounds_.min.z(), bounds_.max.z()};
  framing_ = robustBounds(cloud.points);
  poly_->ShallowCopy(fresh);
  poly_->Modified();
  point_count_ = cloud.size();
  updateColouring();
  emit changed();
}

void CloudLayer::setPoints(const std::vector<Eigen::Vector3f>& pts) {
  vtkPoints* points = poly_->GetPoints();
  auto* height = vtkFloatArray::SafeDownCast(poly_->GetPointData()->GetArray(kHeightArray));
  auto* data = points ? vtkFloatArray::SafeDownCast(points->GetData()) : nullptr;
  if (!data || !height || pts.size() != point_count_) {
    PointCloud cloud;
    cloud.points = pts;
    setCloud(cloud);
    return;
  }
  float* xyz = data->GetPointer(0);
  float* z = height->GetPointer(0);
  bounds_ = Bounds3f{};
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3f& p = pts[i];
    xyz[3 * i] = p.x();
    xyz[3 * i + 1] = p.y();
    xyz[3 * i + 2] = p.z();
    z[i] = p.z();
    if (p.allFinite()) bounds_.extend(p);
  }
  data->Modified();
  height->Modified();
  points->Modified();
  poly_->Modified();
  if (bounds_.valid()) height_range_ = {bounds_.min.z(), bounds_.max.z()};
  updateColouring();
  emit changed();
}

Eigen::Vector3f CloudLayer::pointAt(std::size_t i) const {
  double p[3];
  poly_->GetPoints()->GetPoint(static_cast<vtkIdType>(i), p);
  return {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])};
}

CloudColouring CloudLayer::effectiveColouring() const {
  if (colouring_ == CloudColouring::Intensity && !has_intensity_) return CloudColouring::Uniform;
  if (colouring_ == CloudColouring::Source && !has_source_) return CloudColouring::Uniform;
  return colouring_;
}

std::pair<double, double> CloudLayer::scalarRange() const {
  return effectiveColouring() == CloudColouring::Intensity ? intensity_range_ : height_range_;
}

void CloudLayer::setColouring(CloudColouring c) {
  if (c == colouring_) return;
  colouring_ = c;
  updateColouring();
  emit changed();
}

void CloudLayer::setColourMap(ColourMap map) {
  if (map == map_) return;
  map_ = map;
  updateColouring();
  emit changed();
}

void CloudLayer::setUniformColour(const QColor& c) {
  uniform_colour_ = c;
  updateColouring();
  emit changed();
}

void CloudLayer::setPointSize(double pixels) {
  pixels = std::clamp(pixels, 1.0, 64.0);
  if (pixels == point_size_px_) return;
  point_size_px_ = pixels;
  applyPixelSizes();
  emit changed();
}

void CloudLayer::applyPixelSizes() {
  actor_->GetProperty()->SetPointSize(static_cast<float>(point_size_px_ * devicePixelRatio()));
}

void CloudLayer::setScalarBarVisible(bool visible) {
  scalar_bar_wanted_ = visible;
  applyVisibility();
  emit changed();
}

std::optional<Bounds3f> CloudLayer::bounds() const {
  if (point_count_ == 0 || !bounds_.valid()) return std::nullopt;
  return bounds_;
}

std::optional<Bounds3f> CloudLayer::framingBounds() const {
  if (point_count_ == 0 || !framing_.valid()) return std::nullopt;
  return framing_;
}

void CloudLayer::applyVisibility() {
  actor_->SetVisibility(isVisible());
  const CloudColouring c = effectiveColouring();
  scalar_bar_->SetVisibility(isVisible() && scalar_bar_wanted_ && c != CloudColouring::Uniform &&
                             c != CloudColouring::Source && point_count_ > 0);
}

void CloudLayer::updateColouring() {
  const CloudColouring c = effectiveColouring();
  if (c == CloudColouring::Uniform) {
    mapper_->ScalarVisibilityOff();
    actor_->GetProperty()->SetColor(uniform_colour_.redF(), uniform_colour_.greenF(),
                                    uniform_colour_.blueF());
  } else if (c == CloudColouring::Source) {
    mapper_->ScalarVisibilityOn();
    mapper_->SetColorModeToDirectScalars();  // the RGB of sourceRgb, no lookup table
    mapper_->SelectColorArray(kSourceArray);
  } else {
    const auto [lo, hi] = scalarRange();
    auto lut = makeLookupTable(map_, lo, hi);
    mapper_->ScalarVisibilityOn();
    mapper_->SetColorModeToMapScalars();
    mapper_->SelectColorArray(c == CloudColouring::Height ? kHeightArray : kIntensityArray);
    mapper_->SetLookupTable(lut);
    mapper_->UseLookupTableScalarRangeOn();
    scalar_bar_->SetLookupTable(lut);
    scalar_bar_->SetTitle(c == CloudColouring::Height ? qPrintable(tr("height [m]"))
                                                      : qPrintable(tr("intensity")));
  }
  mapper_->Modified();
  applyVisibility();
}

}  // namespace wl::widgets
