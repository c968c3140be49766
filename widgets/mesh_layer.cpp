#include "widgets/mesh_layer.hpp"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include <utility>

#include "widgets/colour_map.hpp"
#include "widgets/robust_bounds.hpp"

namespace wl::widgets {
namespace {
// Submerged faces: a sea blue, so the sonar part reads at a glance.
constexpr unsigned char kSubmergedRgb[3] = {70, 120, 200};
constexpr const char* kSourceArray = "source_rgb";
}  // namespace

MeshLayer::MeshLayer(QString name, QObject* parent)
    : Layer(std::move(name), parent),
      poly_(vtkSmartPointer<vtkPolyData>::New()),
      mapper_(vtkSmartPointer<vtkPolyDataMapper>::New()),
      actor_(vtkSmartPointer<vtkActor>::New()) {
  mapper_->SetInputData(poly_);
  mapper_->SetScalarModeToUseCellData();
  mapper_->SetColorModeToDirectScalars();
  actor_->SetMapper(mapper_);
  vtkProperty* p = actor_->GetProperty();
  p->SetInterpolationToGouraud();
  p->SetAmbient(0.15);
  p->SetDiffuse(0.8);
  p->SetSpecular(0.15);
  p->SetSpecularPower(20);
  p->BackfaceCullingOff();  // open meshes are seen from both sides
  setColour(colour_);
  addSceneProp(actor_);
}

MeshLayer::~MeshLayer() = default;

void MeshLayer::setMesh(const TriangleMesh& mesh) {
  mesh.checkConsistent();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.vertices.size()));
  bounds_ = Bounds3f{};
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    points->SetPoint(static_cast<vtkIdType>(i), v.x(), v.y(), v.z());
    bounds_.extend(v);
  }
  framing_ = robustBounds(mesh.vertices);
  auto tris = vtkSmartPointer<vtkCellArray>::New();
  tris->AllocateExact(static_cast<vtkIdType>(mesh.faces.size()),
                      3 * static_cast<vtkIdType>(mesh.faces.size()));
  for (const auto& f : mesh.faces) {
    const vtkIdType ids[3] = {f.x(), f.y(), f.z()};
    tris->InsertNextCell(3, ids);
  }
  auto fresh = vtkSmartPointer<vtkPolyData>::New();
  fresh->SetPoints(points);
  fresh->SetPolys(tris);
  mesh_normals_ = mesh.vertex_normals.size() == mesh.vertices.size() && !mesh.vertices.empty();
  if (mesh_normals_) {
    auto normals = vtkSmartPointer<vtkFloatArray>::New();
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(static_cast<vtkIdType>(mesh.vertices.size()));
    for (std::size_t i = 0; i < mesh.vertex_normals.size(); ++i) {
      const auto& n = mesh.vertex_normals[i];
      const float t[3] = {n.x(), n.y(), n.z()};
      normals->SetTypedTuple(static_cast<vtkIdType>(i), t);
    }
    fresh->GetPointData()->SetNormals(normals);
  }
  const bool tint = mesh.face_submerged.size() == mesh.faces.size() && !mesh.faces.empty();
  if (tint) {
    auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colours->SetNumberOfComponents(3);
    colours->SetNumberOfTuples(static_cast<vtkIdType>(mesh.faces.size()));
    const unsigned char above[3] = {static_cast<unsigned char>(colour_.red()),
                                    static_cast<unsigned char>(colour_.green()),
                                    static_cast<unsigned char>(colour_.blue())};
    for (std::size_t i = 0; i < mesh.faces.size(); ++i)
      colours->SetTypedTuple(static_cast<vtkIdType>(i),
                             mesh.face_submerged[i] ? kSubmergedRgb : above);
    fresh->GetCellData()->SetScalars(colours);
  }
  has_source_ = mesh.vertex_source.size() == mesh.vertices.size() && !mesh.vertices.empty();
  if (has_source_) {
    auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
    rgb->SetName(kSourceArray);
    rgb->SetNumberOfComponents(3);
    rgb->SetNumberOfTuples(static_cast<vtkIdType>(mesh.vertices.size()));
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
      rgb->SetTypedTuple(static_cast<vtkIdType>(i), sourceRgb(mesh.vertex_source[i]).data());
    fresh->GetPointData()->AddArray(rgb);
  }
  if (!mesh_normals_ && !mesh.faces.empty()) {
    // Smooth vertex normals from the faces (no splitting: keeps the mesh's vertices).
    auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
    normals->SetInputData(fresh);
    normals->SplittingOff();
    normals->ConsistencyOff();
    normals->ComputePointNormalsOn();
    normals->ComputeCellNormalsOff();
    normals->Update();
    poly_->ShallowCopy(normals->GetOutput());
  } else {
    poly_->ShallowCopy(fresh);
  }
  poly_->Modified();
  tint_ = tint;
  applyColouring();
  faces_ = mesh.faces.size();
  vertices_ = mesh.vertices.size();
  emit changed();
}

void MeshLayer::applyColouring() {
  if (colouredBySource()) {
    mapper_->SetScalarModeToUsePointFieldData();
    mapper_->SelectColorArray(kSourceArray);
    mapper_->SetScalarVisibility(true);
  } else {
    mapper_->SetScalarModeToUseCellData();
    mapper_->SetScalarVisibility(tint_);
  }
  mapper_->Modified();
}

void MeshLayer::setColourBySource(bool on) {
  if (on == by_source_) return;
  by_source_ = on;
  applyColouring();
  emit changed();
}

void MeshLayer::setColour(const QColor& above_water) {
  colour_ = above_water;
  actor_->GetProperty()->SetColor(colour_.redF(), colour_.greenF(), colour_.blueF());
  emit changed();
}

void MeshLayer::setOpacity(double opacity) {
  actor_->GetProperty()->SetOpacity(opacity);
  emit changed();
}

std::optional<Bounds3f> MeshLayer::bounds() const {
  if (vertices_ == 0 || !bounds_.valid()) return std::nullopt;
  return bounds_;
}

std::optional<Bounds3f> MeshLayer::framingBounds() const {
  if (vertices_ == 0 || !framing_.valid()) return std::nullopt;
  return framing_;
}

}  // namespace wl::widgets
