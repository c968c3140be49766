// The fan drawing of bench/sonar/sonar_fan.hpp (docs/sonar.md "Real Oculus ping") on a
// synthetic ping: one bright cell lands where its range and bearing say, dark cells
// stay dark, outside the fan is black, and a detection's marker is drawn at its cell.
#include <QtTest>

#include "bench/sonar/sonar_fan.hpp"

using namespace wl::sonar;

namespace {

// 200 bins of 1 cm from 0.5 m, 64 beams over -30..+30 degrees (uneven, like the
// Oculus's table: wider spacing at the edges), all 10 but cell (170, 40) at 250.
Ping syntheticPing() {
  Ping p;
  p.bins = 200;
  p.beams = 64;
  p.range_start_m = 0.5;
  p.bin_size_m = 0.01;
  for (int b = 0; b < p.beams; ++b) {
    const double u = -1 + 2.0 * b / (p.beams - 1);
    p.bearing_rad.push_back((30.0 * (0.8 * u + 0.2 * u * u * u)) * M_PI / 180);
  }
  p.intensity.assign(static_cast<std::size_t>(p.bins * p.beams), 10);
  p.intensity[p.index(170, 40)] = 250;
  p.validate();
  return p;
}

int grey(const QImage& img, QPointF at) {
  return qGray(img.pixel(static_cast<int>(at.x()), static_cast<int>(at.y())));
}

}  // namespace

class TestSonarFan : public QObject {
  Q_OBJECT

 private slots:
  void nearestBeamFollowsTheTable() {
    const std::vector<double> b{-0.3, -0.1, 0.0, 0.2};
    QCOMPARE(fan::nearestBeam(b, -0.31), 0);
    QCOMPARE(fan::nearestBeam(b, -0.21), 0);
    QCOMPARE(fan::nearestBeam(b, -0.19), 1);
    QCOMPARE(fan::nearestBeam(b, 0.11), 3);
    QCOMPARE(fan::nearestBeam(b, 0.29), 3);
    QCOMPARE(fan::nearestBeam(b, 0.31), -1);
    QCOMPARE(fan::nearestBeam(b, -0.41), -1);
  }

  void brightCellLandsAtItsRangeAndBearing() {
    const Ping p = syntheticPing();
    fan::PanelStyle style;
    style.white = 250;
    const QImage img = fan::drawPanel(p, nullptr, QStringLiteral("t"), style);
    const fan::FanGeometry g = fan::FanGeometry::of(p, style.width);
    QCOMPARE(img.width(), style.width);
    QCOMPARE(img.height(), g.height);
    // The bright cell: range 0.5 + 1.705 m, bearing of beam 40, away from the rings.
    const QPointF bright = g.toPixel(p.binRange(170), p.bearing_rad[40]);
    QCOMPARE(grey(img, bright), 255);
    // A dark cell of the same beam, nearer: 10 of 250 -> 10.
    QCOMPARE(grey(img, g.toPixel(p.binRange(60), p.bearing_rad[40])), 10);
    // Beyond the last bin and nearer than the first: black.
    QCOMPARE(grey(img, g.toPixel(p.rangeMax() + 0.03, 0.05)), 0);
    QCOMPARE(grey(img, g.toPixel(0.3, 0.05)), 0);
  }

  void detectionMarkerIsDrawnAtItsCell() {
    const Ping p = syntheticPing();
    fan::PanelStyle style;
    style.marker = QColor(0, 255, 0);
    style.marker_radius = 3;
    const std::vector<Detection> d{{20, 100.0f, 10.0f}};
    const QImage img = fan::drawPanel(p, &d, QStringLiteral("t"), style);
    const fan::FanGeometry g = fan::FanGeometry::of(p, style.width);
    const QPointF at = g.toPixel(p.binRange(100), p.bearing_rad[20]);
    QCOMPARE(img.pixel(static_cast<int>(at.x()), static_cast<int>(at.y())), qRgb(0, 255, 0));
  }

  void gridPlacesPanelsRowByRow() {
    QImage a(10, 8, QImage::Format_RGB32), b(10, 8, QImage::Format_RGB32);
    a.fill(Qt::red);
    b.fill(Qt::blue);
    const QImage g = fan::composeGrid({a, b, a}, 2);
    QCOMPARE(g.width(), 24);
    QCOMPARE(g.height(), 20);
    QCOMPARE(g.pixel(15, 3), qRgb(0, 0, 255));
    QCOMPARE(g.pixel(3, 15), qRgb(255, 0, 0));
  }
};

QTEST_MAIN(TestSonarFan)
#include "test_sonar_fan.moc"
