#pragma once
// A triangle mesh (seed paper Figs. 13-16) drawn shaded: Gouraud shading with the mesh's
// vertex normals, or normals computed here (vtkPolyDataNormals) when it has none. Faces
// flagged submerged (Algorithm 3's sonar part) are tinted blue, the others one colour.
// Coloured by source instead (setColourBySource), each vertex takes the colour of its
// `source` (mesh.ply: the sensor of its nearest input point; sourceRgb: LiDAR blue, sonar
// red), blended across the faces.
#include <vtkSmartPointer.h>

#include <QColor>

#include "core/geometry/mesh.hpp"
#include "widgets/layer.hpp"

class vtkActor;
class vtkPolyData;
class vtkPolyDataMapper;

namespace wl::widgets {

class MeshLayer : public Layer {
  Q_OBJECT
 public:
  explicit MeshLayer(QString name, QObject* parent = nullptr);
  ~MeshLayer() override;

  // Copies the mesh into VTK (throws wl::Error when its indices are out of range).
  void setMesh(const TriangleMesh& mesh);
  std::size_t faceCount() const { return faces_; }
  std::size_t vertexCount() const { return vertices_; }
  // True when the drawn normals came from the mesh, false when computed here.
  bool usesMeshNormals() const { return mesh_normals_; }

  void setColour(const QColor& above_water);
  // Falls back to the shading above for a mesh without vertex sources (colouredBySource).
  void setColourBySource(bool on);
  bool colourBySource() const { return by_source_; }
  bool colouredBySource() const { return by_source_ && has_source_; }
  void setOpacity(double opacity);

  std::optional<Bounds3f> bounds() const override;
  // The box of nearly all vertices (robustBounds): small stray pieces do not count.
  std::optional<Bounds3f> framingBounds() const override;
  vtkActor* actor() const { return actor_; }
  vtkActor* pickActor() const override { return actor_; }  // its vertices

 private:
  vtkSmartPointer<vtkPolyData> poly_;
  vtkSmartPointer<vtkPolyDataMapper> mapper_;
  vtkSmartPointer<vtkActor> actor_;
  QColor colour_{205, 200, 185};
  std::size_t faces_ = 0, vertices_ = 0;
  bool mesh_normals_ = false;
  bool tint_ = false;        // per-face submerged colours present
  bool has_source_ = false;  // per-vertex source colours present
  bool by_source_ = false;
  Bounds3f bounds_;
  Bounds3f framing_;
  void applyColouring();
};

}  // namespace wl::widgets
