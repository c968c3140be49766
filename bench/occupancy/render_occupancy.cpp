// Renders an occupancy grid as voxels coloured by P(occupied), blue low to red high (seed
// paper Fig. 18), offscreen with VTK, into a PNG for docs/. Input: an occupancy.ply
// (vertex x y z probability, as the pipeline writes it) or, by default, a synthetic jetty
// fused here.
//   xvfb-run -a render_occupancy [--ply occupancy.ply] [--threshold 0.5] --out docs/images/x.png
#include <vtkActor.h>
#include <vtkAutoInit.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/occupancy/occupancy_export.hpp"
#include "core/occupancy/occupancy_fusion.hpp"
#include "tests/common/synthetic_scene.hpp"

// The OpenGL back-end and fonts are registered here (no vtk_module_autoinit in CMake).
VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkRenderingFreeType);

namespace {

// Minimal reader of our own occupancy.ply (binary LE, float x y z probability).
wl::OccupiedVoxels readOccupancyPly(const std::string& file, double voxel_m) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  std::size_t n = 0;
  std::vector<std::string> props;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string w;
    ls >> w;
    if (w == "element") {
      std::string name;
      ls >> name >> n;
    } else if (w == "property") {
      std::string type, name;
      ls >> type >> name;
      props.push_back(name);
    } else if (w == "end_header") {
      break;
    }
  }
  if (props != std::vector<std::string>{"x", "y", "z", "probability"})
    throw std::runtime_error(file + ": expected vertex properties x y z probability");
  wl::OccupiedVoxels v;
  v.voxel_size_m = voxel_m;
  float row[4];
  for (std::size_t i = 0; i < n && in.read(reinterpret_cast<char*>(row), sizeof row); ++i) {
    v.centres.points.emplace_back(row[0], row[1], row[2]);
    v.probability.push_back(row[3]);
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  CLI::App app("Occupancy grid figure: voxels coloured by probability (blue low, red high)");
  std::string ply, out = "occupancy.png", title = "P(occupied)";
  double threshold = 0.5, voxel = 0.08;
  int width = 1600, height = 900;
  double azimuth = -35, elevation = 28, zoom = 1.35;
  app.add_option("--ply", ply, "occupancy.ply to draw (default: a synthetic jetty fused here)");
  app.add_option("--voxel", voxel, "voxel size in metres");
  app.add_option("--threshold", threshold, "lowest probability drawn");
  app.add_option("--out", out, "PNG file");
  app.add_option("--size", width, "image width (height = 9/16 of it)");
  app.add_option("--azimuth", azimuth);
  app.add_option("--elevation", elevation);
  app.add_option("--zoom", zoom);
  app.add_option("--title", title);
  CLI11_PARSE(app, argc, argv);
  height = width * 9 / 16;

  wl::OccupiedVoxels voxels;
  if (!ply.empty()) {
    voxels = readOccupancyPly(ply, voxel);
    std::vector<std::size_t> keep;
    wl::OccupiedVoxels kept;
    kept.voxel_size_m = voxel;
    for (std::size_t i = 0; i < voxels.centres.size(); ++i)
      if (voxels.probability[i] >= threshold) {
        kept.centres.points.push_back(voxels.centres.points[i]);
        kept.probability.push_back(voxels.probability[i]);
      }
    voxels = std::move(kept);
  } else {
    wl::test::SyntheticScanOptions opt;
    opt.scans = 24;
    opt.channels = 32;
    opt.azimuth_steps = 1500;
    opt.noise_m = 0.02;
    const auto set = wl::test::makeSyntheticScans(opt);
    wl::OccupancyParams p;
    p.voxel_size_m = voxel;
    p.max_range_m = 25;
    p.prob_miss = 0.4;  // OctoMap's own, as the figure in docs/occupancy.md was made
    auto res = wl::fuseOccupancy(set.dense, set.scans, p);
    voxels = wl::occupiedCentres(*res.tree, threshold);
    std::printf("synthetic jetty: %zu points, %d scans\n", set.dense.size(), opt.scans);
  }
  std::printf("%zu voxels with P >= %.2f\n", voxels.centres.size(), threshold);

  vtkNew<vtkPoints> pts;
  vtkNew<vtkFloatArray> prob;
  prob->SetName("probability");
  for (std::size_t i = 0; i < voxels.centres.size(); ++i) {
    const auto& c = voxels.centres.points[i];
    pts->InsertNextPoint(c.x(), c.y(), c.z());
    prob->InsertNextValue(voxels.probability[i]);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->GetPointData()->SetScalars(prob);

  vtkNew<vtkCubeSource> cube;
  cube->SetXLength(voxel * 0.95);
  cube->SetYLength(voxel * 0.95);
  cube->SetZLength(voxel * 0.95);
  vtkNew<vtkLookupTable> lut;  // Fig. 18: low probability blue, high red
  lut->SetHueRange(0.667, 0.0);
  lut->SetTableRange(threshold, 1.0);
  lut->Build();
  vtkNew<vtkGlyph3DMapper> mapper;
  mapper->SetInputData(poly);
  mapper->SetSourceConnection(cube->GetOutputPort());
  mapper->ScalingOff();
  mapper->OrientOff();
  mapper->SetLookupTable(lut);
  mapper->SetScalarRange(threshold, 1.0);
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);

  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetTitle(title.c_str());
  bar->SetNumberOfLabels(5);
  bar->SetWidth(0.07);
  bar->SetHeight(0.5);
  bar->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
  bar->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);

  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  ren->AddActor2D(bar);
  ren->SetBackground(1, 1, 1);
  ren->ResetCamera();
  ren->GetActiveCamera()->Elevation(elevation);
  ren->GetActiveCamera()->Azimuth(azimuth);
  ren->GetActiveCamera()->OrthogonalizeViewUp();
  ren->ResetCamera();
  ren->GetActiveCamera()->Zoom(zoom);
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->AddRenderer(ren);
  win->SetSize(width, height);
  win->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->Update();
  vtkNew<vtkPNGWriter> png;
  png->SetFileName(out.c_str());
  png->SetInputConnection(grab->GetOutputPort());
  png->Write();
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
