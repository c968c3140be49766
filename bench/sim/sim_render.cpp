// sim_render MISSION OUT.png [--every N]: left, the LiDAR scans of a simulated mission
// merged with the truth poses (blue, shaded by height) plus the sonar echoes above a
// threshold placed with the truth sonar poses (red, Eqs. 2-5 of the seed paper);
// right, the truth mesh (grey above the waterline, blue below). Offscreen VTK.
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/io/mission.hpp"
#include "core/io/pcd.hpp"
#include "core/io/ply.hpp"
#include "core/io/sonar_ping.hpp"
#include "core/io/tum.hpp"

using namespace wl;

namespace {

void addPoint(vtkPoints* pts, vtkUnsignedCharArray* col, vtkCellArray* verts,
              const Eigen::Vector3d& p, const unsigned char rgb[3]) {
  const vtkIdType id = pts->InsertNextPoint(p.x(), p.y(), p.z());
  col->InsertNextTypedTuple(rgb);
  verts->InsertNextCell(1, &id);
}

vtkNew<vtkTextActor> label(const std::string& text) {
  vtkNew<vtkTextActor> t;
  t->SetInput(text.c_str());
  t->GetTextProperty()->SetFontSize(22);
  t->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  t->SetDisplayPosition(16, 16);
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: sim_render MISSION OUT.png [--every N]\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  const std::string out = argv[2];
  std::size_t every = 10;
  if (argc >= 5 && std::string(argv[3]) == "--every") every = std::stoul(argv[4]);
  const Mission m = readMission(dir);
  const Trajectory lidar = readTum(dir / "truth/trajectory.tum");
  const TriangleMesh mesh = readPlyMesh(dir / "truth/structure.ply");

  vtkNew<vtkPoints> pts;
  vtkNew<vtkUnsignedCharArray> col;
  col->SetNumberOfComponents(3);
  vtkNew<vtkCellArray> verts;
  const Bounds3f b = mesh.bounds();
  std::size_t n_lidar = 0, n_sonar = 0;
  for (std::size_t k = 0; k < m.scans.size(); k += every) {
    const PointCloud c = readPcd(dir / m.scans[k].file);
    for (std::size_t i = 0; i < c.size(); i += 2) {
      const Eigen::Vector3d p = lidar[k].pose * c.points[i].cast<double>();
      const double h =
          std::clamp((p.z() - b.min.z()) / std::max(1e-3f, b.max.z() - b.min.z()), 0.0, 1.0);
      const unsigned char rgb[3] = {static_cast<unsigned char>(40 + 60 * h),
                                    static_cast<unsigned char>(90 + 120 * h), 230};
      addPoint(pts, col, verts, p, rgb);
      ++n_lidar;
    }
  }
  if (m.sonar && std::filesystem::exists(dir / "truth/sonar_trajectory.tum")) {
    const Trajectory sonar = readTum(dir / "truth/sonar_trajectory.tum");
    const auto& s = *m.sonar;
    for (std::size_t k = 0; k < s.pings.size() && k < sonar.size(); k += 2) {
      const SonarPing p = readSonarPgm(dir / s.pings[k].file);
      for (int r = 0; r < p.bins; ++r)
        for (int bm = 0; bm < p.beams; ++bm) {
          if (p.at(r, bm) < 170) continue;  // a plain threshold, for the picture only
          const double range = s.range_min_m + (r + 0.5) * (s.range_max_m - s.range_min_m) / p.bins;
          const double phi = (-s.fan_deg / 2 + (bm + 0.5) * s.fan_deg / p.beams) * M_PI / 180;
          // Eqs. (2)-(4): the sonar-frame point; the truth pose puts it in the structure frame.
          const Eigen::Vector3d q =
              sonar[k].pose * Eigen::Vector3d(range * std::cos(phi), 0, range * std::sin(phi));
          const unsigned char rgb[3] = {220, 50, 40};
          addPoint(pts, col, verts, q, rgb);
          ++n_sonar;
        }
    }
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(pts);
  cloud->SetVerts(verts);
  cloud->GetPointData()->SetScalars(col);

  vtkNew<vtkPoints> mp;
  for (const auto& v : mesh.vertices) mp->InsertNextPoint(v.x(), v.y(), v.z());
  vtkNew<vtkCellArray> tris;
  vtkNew<vtkUnsignedCharArray> fcol;
  fcol->SetNumberOfComponents(3);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const vtkIdType ids[3] = {mesh.faces[f][0], mesh.faces[f][1], mesh.faces[f][2]};
    tris->InsertNextCell(3, ids);
    const bool below = !mesh.face_submerged.empty() && mesh.face_submerged[f];
    const unsigned char above_rgb[3] = {200, 195, 185}, below_rgb[3] = {70, 110, 180};
    fcol->InsertNextTypedTuple(below ? below_rgb : above_rgb);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(mp);
  poly->SetPolys(tris);
  poly->GetCellData()->SetScalars(fcol);

  vtkNew<vtkPolyDataMapper> cm, mm;
  cm->SetInputData(cloud);
  mm->SetInputData(poly);
  vtkNew<vtkActor> ca, ma;
  ca->SetMapper(cm);
  ca->GetProperty()->SetPointSize(1.5);
  ma->SetMapper(mm);

  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->SetSize(1800, 800);
  vtkNew<vtkRenderer> left, right;
  left->SetViewport(0, 0, 0.5, 1);
  right->SetViewport(0.5, 0, 1, 1);
  for (vtkRenderer* r : {left.Get(), right.Get()}) {
    r->SetBackground(0.97, 0.97, 0.95);
    win->AddRenderer(r);
  }
  left->AddActor(ca);
  right->AddActor(ma);
  char text[256];
  std::snprintf(text, sizeof text, "%s: %zu LiDAR points (every %zu-th scan), %zu sonar (red)",
                m.name.c_str(), n_lidar, every, n_sonar);
  auto l1 = label(text);
  auto l2 = label("truth mesh (grey above, blue below the waterline)");
  left->AddViewProp(l1);
  right->AddViewProp(l2);
  // Same oblique camera for both halves.
  const Eigen::Vector3f c = b.center(), sz = b.size();
  const double span = std::max({sz.x(), sz.y(), sz.z()});
  vtkCamera* cam = left->GetActiveCamera();
  cam->SetFocalPoint(c.x(), c.y(), c.z());
  cam->SetPosition(c.x() - 0.55 * span, c.y() - 0.95 * span, c.z() + 0.45 * span);
  cam->SetViewUp(0, 0, 1);
  right->SetActiveCamera(cam);
  right->ResetCamera();  // fit the mesh, keeping the view direction
  cam->Zoom(1.15);
  left->ResetCameraClippingRange();
  win->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->Update();
  vtkNew<vtkPNGWriter> w;
  w->SetFileName(out.c_str());
  w->SetInputConnection(grab->GetOutputPort());
  w->Write();
  std::printf("%s: %zu LiDAR points, %zu sonar points\n", out.c_str(), n_lidar, n_sonar);
  return 0;
}
