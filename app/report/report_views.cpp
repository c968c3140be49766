#include "app/report/report_views.hpp"

#include <vtkImageData.h>
#include <vtkProp.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkWindowToImageFilter.h>

#include <QList>
#include <cstring>

#include "core/io/tum.hpp"
#include "widgets/camera_framing.hpp"
#include "widgets/cloud_layer.hpp"
#include "widgets/mesh_layer.hpp"
#include "widgets/occupancy_layer.hpp"

namespace fs = std::filesystem;

namespace wl::report {
namespace {

// Device pixels per logical pixel for the layers' point sizes and line widths: a print
// picture of ~2000 px across is seen at the size a ~700 px window shows.
constexpr double kPrintPixelRatio = 3.0;

// One off-screen picture of layer from preset, on a white background, in window (one
// window for all the views: its OpenGL context and compiled shaders are re-used, which
// roughly halves the time of the views after the first).
QImage render(vtkRenderWindow* window, widgets::Layer& layer, widgets::ViewPreset preset,
              bool z_down, QSize size) {
  layer.setDevicePixelRatio(kPrintPixelRatio);
  window->SetSize(size.width(), size.height());
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(1.0, 1.0, 1.0);
  window->AddRenderer(renderer);
  for (const auto& p : layer.sceneProps()) renderer->AddViewProp(p);
  if (const auto b = layer.framingBounds())
    widgets::frameBox(renderer, *b, preset, z_down,
                      static_cast<double>(size.width()) / size.height());
  renderer->ResetCameraClippingRange();
  window->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* img = grab->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  QImage out(dims[0], dims[1], QImage::Format_RGB888);
  const auto* src = static_cast<const unsigned char*>(img->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y)  // VTK's rows run bottom-up
    std::memcpy(out.scanLine(dims[1] - 1 - y), src + std::size_t(y) * dims[0] * 3,
                std::size_t(dims[0]) * 3);
  for (const auto& p : layer.sceneProps()) renderer->RemoveViewProp(p);
  window->RemoveRenderer(renderer);
  return out;
}

bool hasSonarSource(const std::vector<std::uint8_t>& source) {
  for (std::uint8_t s : source)
    if (s == 1 || s == 2) return true;
  return false;
}

}  // namespace

bool mapZDown(const ReportInput& in) {
  if (!in.mission_dir.empty()) {
    const fs::path truth = in.mission_dir / "truth" / "trajectory.tum";
    if (fs::is_regular_file(truth)) {
      const Trajectory t = readTum(truth);
      if (!t.empty()) return t.front().pose.linear()(2, 2) < 0;  // sensor z in the structure frame
    }
  }
  const auto& p = in.report["parameters"];
  if (in.mission && in.mission->contains("sonar") && p.contains("sonar_to_lidar_translation_m") &&
      p["sonar_to_lidar_translation_m"].is_array() && p["sonar_to_lidar_translation_m"].size() == 3)
    return p["sonar_to_lidar_translation_m"][2].get<double>() > 0;
  return false;
}

std::vector<ReportView> renderReportViews(const ReportInput& in, QSize size_px, void* display,
                                          const std::function<void(int, int)>& after_each) {
  std::vector<ReportView> views;
  const bool z_down = mapZDown(in);
  const bool occupancy = in.occupancy && !in.occupancy->probability.empty();
  const int total = ((in.mesh && !in.mesh->faces.empty()) || !in.map.points.empty() ? 3 : 0) +
                    (occupancy ? 1 : 0);
  auto done = [&] {
    if (after_each) after_each(int(views.size()), total);
  };
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetDisplayId(display);  // ours: VTK would abort where it fails to open one
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  struct Finalize {  // also when after_each throws
    vtkRenderWindow* w;
    ~Finalize() { w->Finalize(); }
  } finalize{window};
  const std::pair<widgets::ViewPreset, const char*> presets[] = {
      {widgets::ViewPreset::Iso, "iso view"},
      {widgets::ViewPreset::Top, "top view"},
      {widgets::ViewPreset::Side, "side view"}};
  if (in.mesh && !in.mesh->faces.empty()) {
    widgets::MeshLayer layer(QStringLiteral("mesh"));
    layer.setMesh(*in.mesh);
    const bool by_source = hasSonarSource(in.mesh->vertex_source);
    layer.setColourBySource(by_source);
    const QString caption = by_source
                                ? QStringLiteral(
                                      "mesh.ply coloured by source: LiDAR (above water) blue, "
                                      "sonar (below water) red")
                                : QStringLiteral("mesh.ply, shaded");
    for (const auto& [preset, name] : presets) {
      views.push_back({QStringLiteral("Model, %1").arg(QLatin1String(name)), caption,
                       render(window, layer, preset, z_down, size_px), std::nullopt});
      done();
    }
  } else if (!in.map.points.empty()) {
    widgets::CloudLayer layer(QStringLiteral("map"));
    layer.setCloud(in.map);
    layer.setColouring(widgets::CloudColouring::Height);
    layer.setScalarBarVisible(false);
    for (const auto& [preset, name] : presets) {
      views.push_back({QStringLiteral("Map cloud, %1").arg(QLatin1String(name)),
                       QStringLiteral("map.ply (no mesh in this result), coloured by height"),
                       render(window, layer, preset, z_down, size_px), std::nullopt});
      done();
    }
  }
  if (occupancy) {
    widgets::OccupancyLayer layer(QStringLiteral("occupancy"));
    layer.setVoxels(in.occupancy->centres, in.occupancy->probability, in.occupancy->voxel_size_m);
    layer.setThreshold(0.0);  // every voxel of occupancy.ply (all at or above the run's threshold)
    layer.setScalarBarVisible(false);
    views.push_back({QStringLiteral("Occupancy grid, iso view"),
                     QStringLiteral("occupancy.ply: occupied voxels coloured by P(occupied)"),
                     render(window, layer, widgets::ViewPreset::Iso, z_down, size_px),
                     layer.colourRange()});
    done();
  }
  return views;
}

}  // namespace wl::report
