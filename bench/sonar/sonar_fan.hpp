#pragma once
// A sonar ping drawn as a fan in Cartesian coordinates, with a detector's detections
// on top (docs/sonar.md "Real Oculus ping"; bench/sonar/sonar_fan_figure.cpp): x across
// the fan, range upwards from the sonar at the bottom centre, every beam at its own
// bearing from the ping's bearing table, intensity in grey, range rings in metres.
// Nearest-neighbour lookup, so the same ping always gives the same pixels.
#include <QColor>
#include <QImage>
#include <QPointF>
#include <QString>
#include <vector>

#include "core/sonar/detection.hpp"
#include "core/sonar/ping.hpp"

namespace wl::sonar::fan {

// Where the fan lies in a panel of `width` pixels.
struct FanGeometry {
  int width = 0, height = 0;                // the panel
  double scale = 0;                         // pixels per metre
  QPointF apex;                             // the sonar, in pixels
  double range_max = 0;                     // metres, the far edge of the last bin
  double bearing_min = 0, bearing_max = 0;  // radians, the outer beams' bearings

  static FanGeometry of(const Ping& ping, int width);
  // Pixel of a point at range r (metres) and bearing b (radians, positive to the right).
  QPointF toPixel(double range_m, double bearing_rad) const;
};

struct PanelStyle {
  int width = 480;             // pixels; the height follows from the fan's shape
  double white = 0;            // intensity drawn white; 0: the ping's 99.5th percentile
  double ring_step_m = 0;      // range rings every this many metres; 0: chosen from the range
  QColor marker{255, 40, 40};  // the detections
  double marker_radius = 2.0;  // pixels
};

// Intensity drawn white when PanelStyle::white is 0: the 99.5th percentile of the ping.
double whiteLevel(const Ping& ping);
// Ring spacing (metres) that gives 3-6 rings over the range.
double ringStep(double range_max_m);
// The nearest beam to a bearing in an ascending bearing table; -1 outside the fan
// (beyond half a beam spacing past the outer beams).
int nearestBeam(const std::vector<double>& bearing_rad, double bearing);

// One panel: the ping as a fan, its range rings, the detections (none when null) and
// `title` at the top left.
QImage drawPanel(const Ping& ping, const std::vector<Detection>* detections, const QString& title,
                 const PanelStyle& style = {});

// Panels in a grid of `columns`, row by row, on black; all panels the same size.
QImage composeGrid(const std::vector<QImage>& panels, int columns);

}  // namespace wl::sonar::fan
