// Characteristic lengths and the ratio error of the seed paper (Sec. 5, Fig. 19) on boxes
// of known size (docs/metrics.md).
#include <QtTest/QtTest>
#include <cmath>

#include "core/eval/characteristic_lengths.hpp"
#include "core/eval/surface_sampling.hpp"
#include "eval_fixtures.hpp"

using namespace wl;

namespace {

// Box of the given size standing on z = base_z, centred on (cx, cy).
std::vector<Eigen::Vector3f> boxSamples(const Eigen::Vector3f& size, float base_z = 0,
                                        float cx = 12, float cy = -7) {
  const Eigen::Vector3f lo(cx - size.x() / 2, cy - size.y() / 2, base_z);
  return sampleSurface(test::box(lo, lo + size), 0.05).points;
}

}  // namespace

class TestCharacteristicLengths : public QObject {
  Q_OBJECT
 private slots:
  // A 40 x 8 x 10 m box standing on the waterline: each pair of opposite faces holds at
  // least 5 % of the surface (the smallest, 8 x 10, is 80 of 1600 m^2 per face), more than
  // the 1 % trimmed at either end, so the robust extents are the box's edges exactly
  // (float rounding: 1e-3 m). D is measured from the waterline level.
  void boxLengths() {
    const CharacteristicLengths l = measureLengths(boxSamples({40, 8, 10}), 0.0);
    QVERIFY2(std::abs(l.L_m - 40) < 1e-3, qPrintable(QString::number(l.L_m)));
    QVERIFY(std::abs(l.W_m - 8) < 1e-3);
    QVERIFY(std::abs(l.D_m - 10) < 1e-3);
    // Waterline at z = 0.5 m (a tide-shifted split level): the top is 9.5 m above it.
    QVERIFY(std::abs(measureLengths(boxSamples({40, 8, 10}), 0.5).D_m - 9.5) < 1e-3);
  }

  // Reconstruction 10 % too wide: L/W is off by 1/1.1 - 1 = -9.09 %, L/D exact, so the
  // ratio error is the mean of the two, 4.545 %. A uniformly scaled reconstruction (the
  // paper's "Velodyne units" concern) has no ratio error.
  void ratioError() {
    const CharacteristicLengths truth = measureLengths(boxSamples({40, 8, 10}), 0.0);
    const CharacteristicLengths wide = measureLengths(boxSamples({40, 8.8f, 10}), 0.0);
    const auto e = ratioErrorPct(wide, truth);
    QVERIFY(e.has_value());
    QVERIFY2(std::abs(*e - 100 * 0.5 * (1 - 1 / 1.1)) < 1e-3, qPrintable(QString::number(*e)));
    const auto scaled = ratioErrorPct(measureLengths(boxSamples({44, 8.8f, 11}), 0.0), truth);
    QVERIFY(scaled && *scaled < 1e-3);
    // Too low by 1 m (D 9 instead of 10): L/D off by 10/9 - 1 = 11.1 %, mean 5.56 %.
    const auto low = ratioErrorPct(measureLengths(boxSamples({40, 8, 9}), 0.0), truth);
    QVERIFY(low && std::abs(*low - 100 * 0.5 * (10.0 / 9 - 1)) < 1e-3);
    QVERIFY(!ratioErrorPct(CharacteristicLengths{}, truth).has_value());
  }

  // Stray points (0.2 %: spurious water returns far away) do not stretch the extents.
  void robustToOutliers() {
    auto pts = boxSamples({40, 8, 10});
    const std::size_t n = pts.size();
    for (std::size_t i = 0; i < n / 500; ++i)
      pts.push_back(Eigen::Vector3f(80.f + float(i), 30, 25));
    const CharacteristicLengths l = measureLengths(pts, 0.0);
    QVERIFY(std::abs(l.L_m - 40) < 1e-3);
    QVERIFY(std::abs(l.W_m - 8) < 1e-3);
    QVERIFY(std::abs(l.D_m - 10) < 1e-3);
  }
};

QTEST_APPLESS_MAIN(TestCharacteristicLengths)
#include "test_characteristic_lengths.moc"
