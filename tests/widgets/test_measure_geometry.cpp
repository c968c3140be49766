// The Measure tool's geometry without a window: polyline lengths, and the pick of the
// shown point nearest to a click (widgets/measure_geometry.hpp) under a perspective and a
// parallel camera: the clicked point exactly, the surface in front and not the points
// hidden behind it, nothing for a click beside the points or for points behind the
// camera; and the pick's time on 5 million points.
#include <Eigen/Geometry>
#include <QElapsedTimer>
#include <QtTest>
#include <cmath>
#include <random>

#include "widgets/measure_geometry.hpp"

using wl::widgets::PickCamera;
using wl::widgets::pickNearestOnScreen;
using wl::widgets::PickSource;
using wl::widgets::polylineLength;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kW = 800, kH = 600;

// A camera at eye looking at centre with up, as VTK builds it (view: right-handed, eye
// looks along -z; perspective with a vertical view angle, or parallel with half-height).
PickCamera camera(const Eigen::Vector3d& eye, const Eigen::Vector3d& centre,
                  const Eigen::Vector3d& up, double angle_deg, double parallel_half_height = 0) {
  const Eigen::Vector3d f = (centre - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = s.transpose();
  view.block<1, 3>(1, 0) = u.transpose();
  view.block<1, 3>(2, 0) = -f.transpose();
  view(0, 3) = -s.dot(eye);
  view(1, 3) = -u.dot(eye);
  view(2, 3) = f.dot(eye);
  const double n = 0.1, fa = 1000.0, aspect = static_cast<double>(kW) / kH;
  Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
  PickCamera c;
  if (parallel_half_height > 0) {
    proj(0, 0) = 1.0 / (parallel_half_height * aspect);
    proj(1, 1) = 1.0 / parallel_half_height;
    proj(2, 2) = -2.0 / (fa - n);
    proj(2, 3) = -(fa + n) / (fa - n);
    proj(3, 3) = 1.0;
    c.pixel_size_base = 2.0 * parallel_half_height / kH;
  } else {
    const double t = std::tan(angle_deg * kPi / 360.0);
    proj(0, 0) = 1.0 / (t * aspect);
    proj(1, 1) = 1.0 / t;
    proj(2, 2) = -(fa + n) / (fa - n);
    proj(2, 3) = -2.0 * fa * n / (fa - n);
    proj(3, 2) = -1.0;
    c.pixel_size_per_depth = 2.0 * t / kH;
  }
  c.clip_from_world = proj * view;
  c.view_from_world = view;
  c.width_px = kW;
  c.height_px = kH;
  return c;
}

Eigen::Vector2d screen(const PickCamera& c, const Eigen::Vector3d& p) {
  const Eigen::Vector4d q = c.clip_from_world * p.homogeneous();
  return {(q.x() / q.w() + 1) * 0.5 * c.width_px, (1 - q.y() / q.w()) * 0.5 * c.height_px};
}

// A 41 x 41 grid, 0.5 m apart, in the plane z = 0 around the origin.
std::vector<float> grid(float z) {
  std::vector<float> xyz;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j) xyz.insert(xyz.end(), {0.5f * i, 0.5f * j, z});
  return xyz;
}

PickSource source(const std::vector<float>& xyz) {
  PickSource s;
  s.xyz = xyz.data();
  s.count = xyz.size() / 3;
  return s;
}

Eigen::Vector3d point(const std::vector<float>& xyz, std::size_t i) {
  return {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
}

}  // namespace

class TestMeasureGeometry : public QObject {
  Q_OBJECT
 private slots:
  void polylineLengths() {
    QCOMPARE(polylineLength({}), 0.0);
    QCOMPARE(polylineLength({{1, 2, 3}}), 0.0);
    QCOMPARE(polylineLength({{0, 0, 0}, {3, 4, 0}}), 5.0);
    // 5 + 12 (the second leg along z) + 0 (a repeated point adds nothing).
    QCOMPARE(polylineLength({{0, 0, 0}, {3, 4, 0}, {3, 4, 12}, {3, 4, 12}}), 17.0);
  }

  void picksTheClickedPointExactly_data() {
    QTest::addColumn<bool>("parallel");
    QTest::newRow("perspective") << false;
    QTest::newRow("parallel") << true;
  }
  void picksTheClickedPointExactly() {
    QFETCH(bool, parallel);
    const auto xyz = grid(0.0f);
    // Obliquely from above, so depth varies over the grid.
    const PickCamera c = camera({6, -14, 12}, {0, 0, 0}, {0, 0, 1}, 30, parallel ? 8.0 : 0.0);
    for (std::size_t i : {0ul, 100ul, 840ul, 1680ul}) {
      const Eigen::Vector2d s = screen(c, point(xyz, i));
      // A click lands on a whole pixel: up to half a pixel off the projection.
      const auto hit = pickNearestOnScreen({source(xyz)}, c, std::floor(s.x()) + 0.5,
                                           std::floor(s.y()) + 0.5, 6);
      QVERIFY(hit);
      QCOMPARE(hit->index, i);
      QCOMPARE(hit->world, point(xyz, i));  // the stored point, not a ray intersection
      QVERIFY(hit->screen_distance_px <= 0.75);
    }
  }

  void picksTheSurfaceInFrontNotPointsBehindIt() {
    // From straight above: a plane at z = 0 over one at z = -3 whose point lies exactly
    // under the click, the front plane's nearest point 0.07 m (4 px at 20 m) beside it.
    const auto front = grid(0.0f);
    std::vector<float> front_shifted;
    for (std::size_t i = 0; i < front.size() / 3; ++i)
      front_shifted.insert(front_shifted.end(),
                           {front[3 * i] + 0.05f, front[3 * i + 1] + 0.05f, 0.0f});
    const auto behind = grid(-3.0f);
    const PickCamera c = camera({0, 0, 20}, {0, 0, 0}, {0, 1, 0}, 30);
    const Eigen::Vector2d s = screen(c, {0, 0, -3});
    const auto hit =
        pickNearestOnScreen({source(behind), source(front_shifted)}, c, s.x(), s.y(), 12);
    QVERIFY(hit);
    QCOMPARE(hit->source, 1ul);  // the front plane
    QCOMPARE(hit->world.z(), 0.0);
    // With the front plane gone the one behind is what shows there.
    const auto alone = pickNearestOnScreen({source(behind)}, c, s.x(), s.y(), 12);
    QVERIFY(alone);
    QCOMPARE(alone->world, Eigen::Vector3d(0, 0, -3));
  }

  void nothingBesideThePointsOrBehindTheCamera() {
    const auto xyz = grid(0.0f);
    const PickCamera c = camera({0, 0, 20}, {0, 0, 0}, {0, 1, 0}, 30);
    // The grid spans 20 m of the ~10.7 m half-height at 20 m: the corner of the screen
    // holds no point.
    QVERIFY(!pickNearestOnScreen({source(xyz)}, c, 2, 2, 6));
    // Between four grid points, farther than the radius from each.
    const Eigen::Vector2d a = screen(c, {0, 0, 0}), b = screen(c, {0.5, 0.5, 0});
    QVERIFY((b - a).norm() / 2 > 6);
    QVERIFY(!pickNearestOnScreen({source(xyz)}, c, (a.x() + b.x()) / 2, (a.y() + b.y()) / 2, 6));
    // A point behind the eye projects onto the screen too (w < 0): never picked.
    const std::vector<float> back{0.0f, 0.0f, 40.0f};
    QVERIFY(!pickNearestOnScreen({source(back)}, c, kW / 2.0, kH / 2.0, 50));
    QVERIFY(!pickNearestOnScreen({}, c, kW / 2.0, kH / 2.0, 50));
  }

  void layerTransformApplies() {
    const std::vector<float> xyz{0.0f, 0.0f, 0.0f};
    PickSource s = source(xyz);
    s.world_from_local(0, 3) = 2.0;  // the layer moved 2 m along x
    const PickCamera c = camera({0, 0, 20}, {0, 0, 0}, {0, 1, 0}, 30);
    const Eigen::Vector2d p = screen(c, {2, 0, 0});
    const auto hit = pickNearestOnScreen({s}, c, p.x(), p.y(), 3);
    QVERIFY(hit);
    QCOMPARE(hit->world, Eigen::Vector3d(2, 0, 0));
  }

  void fiveMillionPoints() {
    // 5 million points in a 100 m box: the pick's time is what a click costs on a large
    // cloud (one pass, no index). Median of five, printed for docs/user-guide.md.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-50.f, 50.f);
    std::vector<float> xyz(15'000'000);
    for (float& v : xyz) v = u(rng);
    const PickCamera c = camera({0, -150, 80}, {0, 0, 0}, {0, 0, 1}, 30);
    const Eigen::Vector3d target = point(xyz, 1234567);
    std::vector<qint64> ms;
    std::optional<wl::widgets::PickHit> hit;
    for (int k = 0; k < 5; ++k) {
      QElapsedTimer t;
      t.start();
      const Eigen::Vector2d s = screen(c, target);
      hit = pickNearestOnScreen({source(xyz)}, c, s.x(), s.y(), 6);
      ms.push_back(t.elapsed());
    }
    std::sort(ms.begin(), ms.end());
    qInfo("pick on 5,000,000 points: median %lld ms (min %lld, max %lld)", ms[2], ms[0], ms[4]);
    QVERIFY(hit);  // a point of the dense cloud (the front one under the click)
    QVERIFY(hit->screen_distance_px <= 6.0);
  }
};

QTEST_APPLESS_MAIN(TestMeasureGeometry)
#include "test_measure_geometry.moc"
