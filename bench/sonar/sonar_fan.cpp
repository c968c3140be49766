#include "bench/sonar/sonar_fan.hpp"

#include <QFont>
#include <QPainter>
#include <QPainterPath>
#include <QPolygonF>
#include <algorithm>
#include <cmath>

namespace wl::sonar::fan {

namespace {

constexpr int kTop = 30, kBottom = 14, kSide = 44;  // margins, pixels
constexpr double kPi = 3.14159265358979323846;

QFont labelFont(int pixels, bool bold) {
  QFont f(QStringLiteral("DejaVu Sans"));
  f.setPixelSize(pixels);
  f.setBold(bold);
  f.setStyleStrategy(QFont::NoSubpixelAntialias);
  return f;
}

// The ping's samples as grey, nearest bin and nearest beam, black outside the fan.
void drawSamples(QImage& img, const Ping& ping, const FanGeometry& g, double white) {
  const double inv = 255.0 / std::max(white, 1e-9);
  for (int py = 0; py < img.height(); ++py) {
    auto* row = reinterpret_cast<QRgb*>(img.scanLine(py));
    const double dy = (g.apex.y() - (py + 0.5)) / g.scale;
    for (int px = 0; px < img.width(); ++px) {
      const double dx = (px + 0.5 - g.apex.x()) / g.scale;
      const double r = std::hypot(dx, dy);
      const int bin = static_cast<int>(std::floor((r - ping.range_start_m) / ping.bin_size_m));
      if (bin < 0 || bin >= ping.bins || dy <= 0) continue;
      const int beam = nearestBeam(ping.bearing_rad, std::atan2(dx, dy));
      if (beam < 0) continue;
      const int v = static_cast<int>(std::lround(std::min(255.0, ping.at(bin, beam) * inv)));
      row[px] = qRgb(v, v, v);
    }
  }
}

// The fan's outline, range rings every `step` metres with their labels.
void drawRings(QPainter& p, const FanGeometry& g, double step) {
  const QColor ring(80, 170, 255, 200);
  p.setPen(QPen(ring, 1.0));
  p.drawLine(g.apex, g.toPixel(g.range_max, g.bearing_min));
  p.drawLine(g.apex, g.toPixel(g.range_max, g.bearing_max));
  p.setFont(labelFont(11, false));
  const int n = static_cast<int>(std::floor(g.range_max / step + 1e-9));
  for (int k = 1; k <= n; ++k) {
    const double r = k * step;
    QPolygonF arc;
    for (int i = 0; i <= 64; ++i)
      arc << g.toPixel(r, g.bearing_min + (g.bearing_max - g.bearing_min) * i / 64.0);
    p.drawPolyline(arc);
    const QPointF at = g.toPixel(r, g.bearing_min);
    const QString label = QString::number(r, 'g', 3) + QStringLiteral(" m");
    p.drawText(QRectF(at.x() - kSide, at.y() - 7, kSide - 4, 14), Qt::AlignRight | Qt::AlignVCenter,
               label);
  }
}

void drawDetections(QPainter& p, const Ping& ping, const FanGeometry& g,
                    const std::vector<Detection>& dets, const PanelStyle& style) {
  p.setPen(Qt::NoPen);
  p.setBrush(style.marker);
  const double rad = style.marker_radius;
  for (const Detection& d : dets) {
    if (d.beam < 0 || d.beam >= ping.beams) continue;
    const QPointF at = g.toPixel(ping.binRange(d.bin), ping.bearing_rad[d.beam]);
    p.drawEllipse(at, rad, rad);
  }
}

}  // namespace

FanGeometry FanGeometry::of(const Ping& ping, int width) {
  FanGeometry g;
  g.width = width;
  g.range_max = ping.rangeMax();
  g.bearing_min = ping.bearing_rad.empty() ? 0 : ping.bearing_rad.front();
  g.bearing_max = ping.bearing_rad.empty() ? 0 : ping.bearing_rad.back();
  const double x_min = std::min(0.0, g.range_max * std::sin(g.bearing_min));
  const double x_max = std::max(0.0, g.range_max * std::sin(g.bearing_max));
  const double span = std::max(x_max - x_min, 1e-6);
  g.scale = (width - 2 * kSide) / span;
  g.height = kTop + static_cast<int>(std::ceil(g.range_max * g.scale)) + kBottom;
  g.apex = QPointF(kSide - x_min * g.scale, kTop + g.range_max * g.scale);
  return g;
}

QPointF FanGeometry::toPixel(double range_m, double bearing_rad) const {
  return {apex.x() + range_m * std::sin(bearing_rad) * scale,
          apex.y() - range_m * std::cos(bearing_rad) * scale};
}

double whiteLevel(const Ping& ping) {
  if (ping.intensity.empty()) return 1;
  std::vector<std::uint16_t> v = ping.intensity;
  const std::size_t k = static_cast<std::size_t>(0.995 * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return std::max<double>(1, v[k]);
}

double ringStep(double range_max_m) {
  for (double s : {0.01, 0.02, 0.05, 0.1, 0.2, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 25.0, 50.0})
    if (range_max_m / s <= 6) return s;
  return 100;
}

int nearestBeam(const std::vector<double>& b, double bearing) {
  if (b.empty()) return -1;
  const double half_first = b.size() > 1 ? 0.5 * (b[1] - b[0]) : kPi / 360;
  const double half_last = b.size() > 1 ? 0.5 * (b.back() - b[b.size() - 2]) : kPi / 360;
  if (bearing < b.front() - half_first || bearing > b.back() + half_last) return -1;
  const auto it = std::lower_bound(b.begin(), b.end(), bearing);
  if (it == b.begin()) return 0;
  if (it == b.end()) return static_cast<int>(b.size()) - 1;
  const auto i = static_cast<int>(it - b.begin());
  return (bearing - b[i - 1] <= b[i] - bearing) ? i - 1 : i;
}

QImage drawPanel(const Ping& ping, const std::vector<Detection>* detections, const QString& title,
                 const PanelStyle& style) {
  const FanGeometry g = FanGeometry::of(ping, style.width);
  QImage img(g.width, g.height, QImage::Format_RGB32);
  img.fill(Qt::black);
  drawSamples(img, ping, g, style.white > 0 ? style.white : whiteLevel(ping));
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing, true);
  drawRings(p, g, style.ring_step_m > 0 ? style.ring_step_m : ringStep(g.range_max));
  if (detections) drawDetections(p, ping, g, *detections, style);
  p.setPen(Qt::white);
  p.setFont(labelFont(15, true));
  p.drawText(QRectF(8, 4, g.width - 16, kTop - 6), Qt::AlignLeft | Qt::AlignVCenter, title);
  return img;
}

QImage composeGrid(const std::vector<QImage>& panels, int columns) {
  if (panels.empty() || columns < 1) return {};
  constexpr int kGap = 4;
  const int w = panels.front().width(), h = panels.front().height();
  const int n = static_cast<int>(panels.size());
  const int cols = std::min(columns, n), rows = (n + cols - 1) / cols;
  QImage out(cols * w + (cols - 1) * kGap, rows * h + (rows - 1) * kGap, QImage::Format_RGB32);
  out.fill(QColor(60, 60, 60));
  QPainter p(&out);
  for (int i = 0; i < n; ++i)
    p.drawImage(QPoint((i % cols) * (w + kGap), (i / cols) * (h + kGap)), panels[i]);
  return out;
}

}  // namespace wl::sonar::fan
