#pragma once
// The report's pictures of the model, rendered off screen at print resolution with the
// GUI's own layers (widgets/: MeshLayer, OccupancyLayer, CloudLayer) and view presets
// (widgets/camera_framing.hpp): the mesh (or, without one, the map cloud) from the iso,
// top and side directions, and the occupancy grid by P(occupied). VTK's Debian build
// renders through GLX, so an X display is needed (`xvfb-run` on a headless machine);
// without one no picture is made and the report says why (docs/cli.md "report").
#include <QImage>
#include <QSize>
#include <QString>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "app/report/report_input.hpp"

namespace wl::report {

struct ReportView {
  QString title;    // "Model, iso view"
  QString caption;  // what the colours mean
  QImage image;
  // The occupancy view: the probabilities at the blue and red ends of its colour map.
  std::optional<std::pair<double, double>> probability_range;
};

// The views of in, each size_px, rendered on display (an open Xlib Display* with GLX:
// XDisplay::handle()).
// after_each(done, total): after every view (it may throw to stop).
std::vector<ReportView> renderReportViews(
    const ReportInput& in, QSize size_px, void* display,
    const std::function<void(int done, int total)>& after_each = {});

// The map frame's z axis points down (docs/architecture.md "The viewport"): from the
// truth's first sensor pose when the mission has one, else from the sonar mounted below
// the LiDAR (sonar_to_lidar z > 0), else false.
bool mapZDown(const ReportInput& in);

}  // namespace wl::report
