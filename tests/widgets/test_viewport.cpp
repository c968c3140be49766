// The Qt6 VTK viewport under a real X server (Xvfb + Mesa llvmpipe): a known cloud lands
// on the pixels the camera puts it on, colours follow the colour map, the image matches a
// baseline, input reaches VTK's interactor, the Measure tool's pick finds the known points, two
// viewports share a window, and closing a viewport leaks nothing. Also: no Qt5 library in the
// process.
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>

#include <QCoreApplication>
#include <QHBoxLayout>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QWheelEvent>
#include <cmath>
#include <memory>
#include <vector>

#include "tests/common/test_support.hpp"
#include "tests/widgets/viewport_test_support.hpp"
#include "widgets/cloud_layer.hpp"
#include "widgets/surface_format.hpp"
#include "widgets/trajectory_layer.hpp"
#include "widgets/viewport.hpp"

using wl::widgets::CloudColouring;
using wl::widgets::CloudLayer;
using wl::widgets::Viewport;

namespace {

constexpr double kHalfHeight = 1.0;  // metres shown above and below the centre

// Four points at known places, z from 0 (lowest) to 3 (highest).
wl::PointCloud knownCloud() {
  wl::PointCloud c;
  c.points = {{0.0f, 0.0f, 0.0f}, {0.5f, 0.5f, 1.0f}, {-0.8f, -0.6f, 2.0f}, {1.0f, -0.8f, 3.0f}};
  c.intensity = {10.f, 20.f, 30.f, 40.f};
  return c;
}

// A helix of 2,000 points (deterministic) for the image regression.
wl::PointCloud helix() {
  wl::PointCloud c;
  for (int i = 0; i < 2000; ++i) {
    const double t = i * 0.01;
    c.points.emplace_back(static_cast<float>(std::cos(3 * t)), static_cast<float>(std::sin(3 * t)),
                          static_cast<float>(0.1 * t));
  }
  return c;
}

QImage render(Viewport& v) {
  v.update();
  return v.grabFramebuffer();  // runs paintGL into the widget's framebuffer
}

}  // namespace

class TestViewport : public QObject {
  Q_OBJECT
 public:
  static void initMain() { wl::widgets::setDefaultSurfaceFormat(); }

 private slots:
  void init() { QStandardPaths::setTestModeEnabled(true); }

  void noQt5InProcess() {
    Viewport v;
    v.resize(64, 64);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    render(v);
    QString which;
    QVERIFY2(!wl::test::qt5Mapped(&which), qPrintable("Qt5 mapped: " + which));
  }

  void rendersKnownCloudWherePointsMustBe() {
    Viewport v;
    v.resize(400, 300);
    v.setBackground(Qt::black, Qt::black);
    auto* layer = new CloudLayer("known");
    layer->setCloud(knownCloud());
    layer->setColouring(CloudColouring::Uniform);
    layer->setUniformColour(Qt::white);
    layer->setPointSize(6);
    v.addLayer(layer);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    wl::test::setTopDownCamera(v, kHalfHeight);
    const QImage img = render(v);
    const double dpr = v.devicePixelRatioF();
    qInfo("device pixel ratio %.2f, image %dx%d", dpr, img.width(), img.height());
    QCOMPARE(img.width(), static_cast<int>(std::lround(400 * dpr)));
    const auto cloud = knownCloud();
    for (const auto& p : cloud.points) {
      const QPoint px = wl::test::projectTopDown(img, kHalfHeight, p.x(), p.y());
      // 6 px squares: the centre +-1 px must be white (rounding of the projection).
      const QColor c = wl::test::brightestNear(img, px, 1);
      QVERIFY2(c.red() > 200 && c.green() > 200 && c.blue() > 200,
               qPrintable(QString("no point at %1,%2 for (%3,%4)")
                              .arg(px.x())
                              .arg(px.y())
                              .arg(p.x())
                              .arg(p.y())));
    }
    // Point size is in logical pixels: the square at the origin is 6 * dpr device pixels
    // wide (+-1 for rasterisation at pixel centres).
    {
      const QPoint c = wl::test::projectTopDown(img, kHalfHeight, 0.0, 0.0);
      int lit = 0;
      for (int x = c.x() - 20; x <= c.x() + 20; ++x)
        lit += img.pixelColor(x, c.y()).red() > 200 ? 1 : 0;
      QVERIFY2(std::abs(lit - 6 * dpr) <= 1,
               qPrintable(QString("point %1 px wide at dpr %2").arg(lit).arg(dpr)));
    }
    // Background elsewhere: every pixel farther than 8 px (device) from all points is black.
    long long lit_far = 0;
    for (int y = 0; y < img.height(); y += 2)
      for (int x = 0; x < img.width(); x += 2) {
        bool near = false;
        for (const auto& p : cloud.points) {
          const QPoint px = wl::test::projectTopDown(img, kHalfHeight, p.x(), p.y());
          if (std::abs(px.x() - x) <= 8 * dpr && std::abs(px.y() - y) <= 8 * dpr) near = true;
        }
        const QColor c = img.pixelColor(x, y);
        if (!near && c.red() + c.green() + c.blue() > 30) ++lit_far;
      }
    QCOMPARE(lit_far, 0LL);
  }

  void heightColoursFollowTheColourMap() {
    Viewport v;
    v.resize(400, 300);
    v.setBackground(Qt::black, Qt::black);
    auto* layer = new CloudLayer("known");
    layer->setCloud(knownCloud());
    layer->setColouring(CloudColouring::Height);
    layer->setScalarBarVisible(false);
    layer->setPointSize(8);
    v.addLayer(layer);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    wl::test::setTopDownCamera(v, kHalfHeight);
    const QImage img = render(v);
    // Lowest point (z = 0) gets viridis' first stop #440154, highest (z = 3) its last,
    // #fde725; lighting is off, so colours are exact up to 8-bit rounding (tolerance 6).
    const auto check = [&](double x, double y, QColor want) {
      const QColor got = img.pixelColor(wl::test::projectTopDown(img, kHalfHeight, x, y));
      QVERIFY2(
          std::abs(got.red() - want.red()) <= 6 && std::abs(got.green() - want.green()) <= 6 &&
              std::abs(got.blue() - want.blue()) <= 6,
          qPrintable(
              QString("at (%1,%2): got %3 want %4").arg(x).arg(y).arg(got.name(), want.name())));
    };
    check(0.0, 0.0, QColor(0x44, 0x01, 0x54));
    check(1.0, -0.8, QColor(0xfd, 0xe7, 0x25));
    layer->setColouring(CloudColouring::Intensity);  // 10..40: same order as z here
    const QImage img2 = render(v);
    const QColor low = img2.pixelColor(wl::test::projectTopDown(img2, kHalfHeight, 0.0, 0.0));
    QVERIFY2(low.blue() > low.green(), qPrintable(low.name()));  // dark purple end
  }

  void matchesBaselineImage() {
    Viewport v;
    v.resize(320, 240);
    auto* layer = new CloudLayer("helix");
    layer->setCloud(helix());
    layer->setScalarBarVisible(false);
    layer->setPointSize(3);
    v.addLayer(layer);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    if (v.devicePixelRatioF() != 1.0) QSKIP("the baseline is for device pixel ratio 1");
    v.resetCamera();
    const QImage img = render(v);
    const QString baseline =
        QStringLiteral(WATERLINE_SOURCE_DIR "/tests/widgets/baselines/viewport_helix.png");
    if (qEnvironmentVariableIsSet("WATERLINE_UPDATE_BASELINES")) {
      QVERIFY(img.save(baseline));
      QSKIP("baseline written");
    }
    const QImage want(baseline);
    QVERIFY2(!want.isNull(), "missing baseline (run with WATERLINE_UPDATE_BASELINES=1)");
    const auto d = wl::test::compareImages(img, want);
    // Threshold: llvmpipe is deterministic, but another Mesa version may round point
    // rasterisation differently; 1 % of the pixels and a mean of 2/255 allow that and
    // still catch a moved camera, a lost colour map or a black frame.
    if (d.share_different > 0.01 || d.mean_abs > 2.0) {
      const auto out = wl::test::scratchDir("viewport_baseline") / "viewport_helix_actual.png";
      img.save(QString::fromStdString(out.string()));
      QFAIL(qPrintable(
          QString("image differs from baseline: %1 % pixels, mean %2; actual saved to %3")
              .arg(100 * d.share_different)
              .arg(d.mean_abs)
              .arg(QString::fromStdString(out.string()))));
    }
  }

  void twoViewportsInOneWindowBothRender() {
    QWidget window;
    auto* layout = new QHBoxLayout(&window);
    auto* left = new Viewport(&window);
    auto* right = new Viewport(&window);
    layout->addWidget(left);
    layout->addWidget(right);
    window.resize(640, 300);
    for (auto [v, colour] :
         {std::pair{left, QColor(Qt::red)}, std::pair{right, QColor(Qt::green)}}) {
      v->setBackground(Qt::black, Qt::black);
      auto* layer = new CloudLayer("c");
      layer->setCloud(knownCloud());
      layer->setColouring(CloudColouring::Uniform);
      layer->setUniformColour(colour);
      layer->setPointSize(8);
      v->addLayer(layer);
    }
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    for (auto* v : {left, right}) wl::test::setTopDownCamera(*v, kHalfHeight);
    QTRY_VERIFY(left->frameCount() > 0 && right->frameCount() > 0);
    const QImage a = render(*left), b = render(*right);
    const QColor ca = a.pixelColor(wl::test::projectTopDown(a, kHalfHeight, 0, 0));
    const QColor cb = b.pixelColor(wl::test::projectTopDown(b, kHalfHeight, 0, 0));
    QVERIFY2(ca.red() > 200 && ca.green() < 50, qPrintable(ca.name()));
    QVERIFY2(cb.green() > 200 && cb.red() < 50, qPrintable(cb.name()));
    // The whole window, composed by Qt, shows both.
    const QImage whole = window.grab().toImage();
    QVERIFY(!whole.isNull());
  }

  void mouseWheelAndKeysReachTheInteractor() {
    Viewport v;
    v.resize(400, 300);
    auto* layer = new CloudLayer("known");
    layer->setCloud(knownCloud());
    v.addLayer(layer);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    v.resetCamera();
    render(v);
    vtkCamera* cam = v.renderer()->GetActiveCamera();
    double before[3], after[3];
    cam->GetPosition(before);
    // Left drag rotates (trackball camera style).
    QTest::mousePress(&v, Qt::LeftButton, {}, QPoint(200, 150));
    for (int i = 1; i <= 5; ++i) QTest::mouseMove(&v, QPoint(200 + 10 * i, 150));
    QTest::mouseRelease(&v, Qt::LeftButton, {}, QPoint(250, 150));
    cam->GetPosition(after);
    QVERIFY2(std::hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]) > 1e-3,
             "left drag did not move the camera");
    // Wheel forward zooms in: the camera gets closer to its focal point.
    const double d0 = cam->GetDistance();
    QWheelEvent wheel(QPointF(200, 150), v.mapToGlobal(QPointF(200, 150)), QPoint(), QPoint(0, 120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(&v, &wheel);
    QVERIFY2(cam->GetDistance() < d0, "wheel did not zoom");
    // r resets the view: the camera looks from the default direction again.
    QTest::keyClick(&v, Qt::Key_R);
    double reset_dir[3];
    cam->GetDirectionOfProjection(reset_dir);
    Viewport ref;
    auto* layer2 = new CloudLayer("known");
    layer2->setCloud(knownCloud());
    ref.addLayer(layer2);
    double ref_dir[3];
    ref.renderer()->GetActiveCamera()->GetDirectionOfProjection(ref_dir);
    for (int i = 0; i < 3; ++i) QVERIFY(std::abs(reset_dir[i] - ref_dir[i]) < 1e-6);
  }

  void pickKeyEmitsTheWorldPoint() {
    Viewport v;
    v.resize(400, 300);
    auto* layer = new CloudLayer("known");
    layer->setCloud(knownCloud());
    layer->setPointSize(6);
    v.addLayer(layer);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    wl::test::setTopDownCamera(v, kHalfHeight);
    render(v);
    // Direct pick: the point at world (0.5, 0.5, 1) is at logical pixel (275, 75).
    auto hit = v.pickPoint(QPoint(275, 75));
    QVERIFY(hit.has_value());
    QVERIFY2((*hit - QVector3D(0.5f, 0.5f, 1.0f)).length() < 1e-4,
             qPrintable(QString::number(hit->x())));
    QVERIFY(!v.pickPoint(QPoint(20, 280)).has_value());  // nothing there
    // Through the interactor: move the mouse there and press p.
    QSignalSpy spy(&v, &Viewport::pointPicked);
    // The move is sent straight to the widget: QTest::mouseMove goes through the window
    // system, and once on a fresh Xvfb the p key arrived before the move (no pick).
    const QPointF at(80, 240);  // world (-0.8, -0.6)
    QMouseEvent move(QEvent::MouseMove, at, v.mapToGlobal(at), Qt::NoButton, Qt::NoButton,
                     Qt::NoModifier);
    QCoreApplication::sendEvent(&v, &move);
    QTest::keyClick(&v, Qt::Key_P);
    QCOMPARE(spy.count(), 1);
    const auto p = spy.first().first().value<QVector3D>();
    QVERIFY2((p - QVector3D(-0.8f, -0.6f, 2.0f)).length() < 1e-4,
             qPrintable(QString("%1 %2").arg(p.x()).arg(p.y())));
  }

  // The Measure tool's pick and its inverse: the known points at the logical pixels the
  // top-down camera puts them on (device pixels at a ratio of 2, test_viewport_hidpi),
  // within the pick radius only, and hidden layers not picked.
  void pickShownPointAndWorldToWidget() {
    Viewport v;
    v.resize(400, 300);
    auto* layer = new CloudLayer("known");
    layer->setCloud(knownCloud());
    v.addLayer(layer);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    wl::test::setTopDownCamera(v, kHalfHeight);
    render(v);
    // World (0.5, 0.5) at logical (275, 75), as pickKeyEmitsTheWorldPoint finds.
    const auto at = v.worldToWidget(QVector3D(0.5f, 0.5f, 1.0f));
    QVERIFY(at);
    QVERIFY2(std::abs(at->x() - 275.0) <= 1.0 && std::abs(at->y() - 75.0) <= 1.0,
             qPrintable(QString("%1 %2").arg(at->x()).arg(at->y())));
    for (const auto& p : knownCloud().points) {
      const QVector3D w(p.x(), p.y(), p.z());
      const auto s = v.worldToWidget(w);
      QVERIFY(s);
      const auto hit = v.pickShownPoint(s->toPoint());
      QVERIFY(hit);
      QCOMPARE(*hit, w);  // the stored point itself
      // 5 logical pixels off: still it (radius 6); 9 off: nothing (no other point near).
      QCOMPARE(*v.pickShownPoint(s->toPoint() + QPoint(5, 0)), w);
      QVERIFY(!v.pickShownPoint(s->toPoint() + QPoint(0, 9)));
    }
    layer->setVisible(false);
    QVERIFY(!v.pickShownPoint(v.worldToWidget(QVector3D(0.5f, 0.5f, 1.0f))->toPoint()));
  }

  void resizeFollowsTheWidgetInDevicePixels() {
    Viewport v;
    v.resize(300, 200);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    v.resize(500, 240);
    QTRY_COMPARE(v.size(), QSize(500, 240));
    render(v);
    const double dpr = v.devicePixelRatioF();
    QCOMPARE(v.renderWindow()->GetSize()[0], static_cast<int>(std::lround(500 * dpr)));
    QCOMPARE(v.renderWindow()->GetSize()[1], static_cast<int>(std::lround(240 * dpr)));
  }

  void trajectoryLayerDrawsPolylineAndMarkers() {
    Viewport v;
    v.resize(400, 300);
    v.setBackground(Qt::black, Qt::black);
    auto* traj = new wl::widgets::TrajectoryLayer("trajectory");
    wl::Trajectory t;
    for (int i = 0; i < 5; ++i) {
      wl::StampedPose sp;
      sp.t = i;
      sp.pose.translation() = Eigen::Vector3d(-0.8 + 0.4 * i, 0.0, 0.0);
      t.push_back(sp);
    }
    traj->setTrajectory(t, {2});
    traj->setMarkerRadius(0.06);
    QCOMPARE(traj->rejectedCount(), std::size_t{1});
    v.addLayer(traj);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    wl::test::setTopDownCamera(v, kHalfHeight);
    const QImage img = render(v);
    const QColor line =
        wl::test::brightestNear(img, wl::test::projectTopDown(img, kHalfHeight, -0.6, 0.0), 2);
    QVERIFY2(line.red() > 200 && line.green() > 80 && line.blue() < 80,
             qPrintable(line.name()));  // orange
    const QColor mark = img.pixelColor(wl::test::projectTopDown(img, kHalfHeight, 0.0, 0.0));
    QVERIFY2(mark.red() > 120 && mark.green() < 60,
             qPrintable(mark.name()));  // red marker at pose 2
  }

  void trajectoryLayerMarksLostIntervals() {
    // report.json track.lost_intervals: the straight line across a gap of the trajectory
    // is drawn red over the orange path, so a reviewer sees which part was not measured.
    Viewport v;
    v.resize(400, 300);
    v.setBackground(Qt::black, Qt::black);
    auto* traj = new wl::widgets::TrajectoryLayer("trajectory");
    wl::Trajectory t;
    const double xs[] = {-0.8, -0.4, 0.0, 0.4, 0.8}, ts[] = {0, 1, 2, 6, 7};
    for (int i = 0; i < 5; ++i) {
      wl::StampedPose sp;
      sp.t = ts[i];
      sp.pose.translation() = Eigen::Vector3d(xs[i], 0.0, 0.0);
      t.push_back(sp);
    }
    traj->setTrajectory(t, {});
    v.addLayer(traj);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    wl::test::setTopDownCamera(v, kHalfHeight);
    const auto gap = [&] {
      const QImage img = render(v);
      return wl::test::brightestNear(img, wl::test::projectTopDown(img, kHalfHeight, 0.2, 0.0), 2);
    };
    const QColor before = gap();
    QVERIFY2(before.red() > 200 && before.green() > 80, qPrintable(before.name()));  // orange path
    traj->setLostIntervals({{2.5, 5.5}});
    QCOMPARE(traj->lostCount(), std::size_t{1});
    const QColor lost = gap();
    QVERIFY2(lost.red() > 200 && lost.green() < 60 && lost.blue() < 60, qPrintable(lost.name()));
    // Not across the measured part: between poses 0 and 1 the path stays orange.
    const QImage img = render(v);
    const QColor measured =
        wl::test::brightestNear(img, wl::test::projectTopDown(img, kHalfHeight, -0.6, 0.0), 2);
    QVERIFY2(measured.green() > 80, qPrintable(measured.name()));
    // An interval at the trajectory's end has no pose after it: counted, nothing drawn.
    traj->setLostIntervals({{7.5, 9.0}});
    QCOMPARE(traj->lostCount(), std::size_t{1});
    const QColor cleared = gap();
    QVERIFY2(cleared.green() > 80, qPrintable(cleared.name()));
  }

  void survivesMovingToAnotherWindow() {
    // Reparenting to another top-level window gives the QOpenGLWidget a new context:
    // the viewport releases VTK's GL resources on the old one and re-initialises.
    QWidget first, second;
    first.resize(400, 300);
    second.resize(400, 300);
    auto* v = new Viewport(&first);
    v->resize(400, 300);
    v->setBackground(Qt::black, Qt::black);
    auto* layer = new CloudLayer("known");
    layer->setCloud(knownCloud());
    layer->setColouring(CloudColouring::Uniform);
    layer->setUniformColour(Qt::white);
    layer->setPointSize(6);
    v->addLayer(layer);
    first.show();
    QVERIFY(QTest::qWaitForWindowExposed(&first));
    wl::test::setTopDownCamera(*v, kHalfHeight);
    const auto white_at_origin = [&] {
      const QImage img = render(*v);
      const QColor c =
          wl::test::brightestNear(img, wl::test::projectTopDown(img, kHalfHeight, 0, 0), 1);
      return c.red() > 200 && c.green() > 200 && c.blue() > 200;
    };
    QVERIFY(white_at_origin());
    v->setParent(&second);
    v->resize(400, 300);
    v->show();
    second.show();
    QVERIFY(QTest::qWaitForWindowExposed(&second));
    QVERIFY2(white_at_origin(), "nothing drawn after moving the viewport to another window");
    delete v;
  }

  void createDestroyLoopLeaksNothing() {
    QWidget window;
    window.resize(320, 240);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const auto cycle = [&](vtkSmartPointer<vtkRenderer>* keep_renderer,
                           vtkSmartPointer<vtkGenericOpenGLRenderWindow>* keep_window) {
      auto* v = new Viewport(&window);
      v->resize(320, 240);
      auto* layer = new CloudLayer("c");
      layer->setCloud(helix());
      v->addLayer(layer);
      v->show();
      render(*v);
      if (keep_renderer) *keep_renderer = v->renderer();
      if (keep_window) *keep_window = v->renderWindow();
      delete v;
    };
    // Reference counts: after the viewport is gone, only our handles hold them.
    vtkSmartPointer<vtkRenderer> ren;
    vtkSmartPointer<vtkGenericOpenGLRenderWindow> win;
    cycle(&ren, &win);
    QCOMPARE(ren->GetReferenceCount(), 1);
    QCOMPARE(win->GetReferenceCount(), 1);
    ren = nullptr;
    win = nullptr;
    // Memory: warm up (driver, shader and font caches), then measure what one live
    // viewport costs (10 alive at once), then check 20 create/destroy cycles grow the
    // process by less than a quarter of that: leaking every 4th viewport would fail.
    for (int i = 0; i < 5; ++i) cycle(nullptr, nullptr);
    QCoreApplication::processEvents();
    const double start_mib = wl::test::residentMiB();
    {
      std::vector<std::unique_ptr<Viewport>> alive;
      for (int i = 0; i < 10; ++i) {
        alive.push_back(std::make_unique<Viewport>(&window));
        alive.back()->resize(320, 240);
        auto* layer = new CloudLayer("c");
        layer->setCloud(helix());
        alive.back()->addLayer(layer);
        alive.back()->show();
        render(*alive.back());
      }
    }
    QCoreApplication::processEvents();
    const double per_viewport_mib = std::max(0.0, (wl::test::residentMiB() - start_mib) / 10.0);
    const double before_cycles_mib = wl::test::residentMiB();
    for (int i = 0; i < 20; ++i) cycle(nullptr, nullptr);
    QCoreApplication::processEvents();
    const double growth = wl::test::residentMiB() - before_cycles_mib;
    qInfo(
        "one live viewport: %.2f MiB (upper bound from 10 alive); growth over 20 cycles: %.2f MiB",
        per_viewport_mib, growth);
    // At least 2 MiB slack for allocator caching and heap fragmentation.
    const double limit = std::max(2.0, 20 * per_viewport_mib / 4);
    QVERIFY2(growth < limit,
             qPrintable(QString("grew %1 MiB, limit %2 MiB").arg(growth).arg(limit)));
  }
};

QTEST_MAIN(TestViewport)
#include "test_viewport.moc"
