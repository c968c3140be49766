#pragma once
// What every GUI test of tests/gui shares: the application set-up, finding a window's
// parts by object name, showing a window, grabbing the viewport, waiting for a signal,
// answering a modal dialog, a tiny simulated mission and the pipeline run on it.
//
// Tests reach the window's widgets and layers by their object names (the names the
// application sets, listed in docs/architecture.md, "Testing the GUI"), so a test reads
// like what a user does and the window needs no getters for tests.
#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTimer>
#include <QWidget>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "core/common/progress.hpp"
#include "core/pipeline/pipeline.hpp"
#include "core/sim/simulator.hpp"
#include "tests/common/test_support.hpp"
#include "widgets/surface_format.hpp"
#include "widgets/viewport.hpp"

namespace wl::test::gui {

// The descendant of root named `name` (QObject::objectName) of type T. A name that is
// missing or of another type is a broken test, not a state of the window: it stops the
// test binary with the name and the type (qFatal) rather than returning a null pointer.
template <class T>
T* child(const QObject& root, const char* name) {
  T* c = root.findChild<T*>(QString::fromLatin1(name));
  if (!c)
    qFatal("no %s named \"%s\" under \"%s\"", T::staticMetaObject.className(), name,
           qPrintable(root.objectName()));
  return c;
}

// From each test class's initMain(): the OpenGL surface format the viewport needs must be
// set before the QApplication exists.
inline void prepareApplication() { wl::widgets::setDefaultSurfaceFormat(); }

// From each test class's initTestCase(): settings and caches go to Qt's test locations,
// never the user's.
inline void isolateSettings() { QStandardPaths::setTestModeEnabled(true); }

// Resizes and shows w, then waits until the X server has exposed it (false if it never is).
[[nodiscard]] inline bool showExposed(QWidget& w, QSize size = QSize(1100, 700)) {
  w.resize(size);
  w.show();
  return QTest::qWaitForWindowExposed(&w);
}

// The picture of the window's viewport (object name "viewport") after a repaint, RGB32.
inline QImage grabViewport(const QObject& window) {
  auto* v = child<wl::widgets::Viewport>(window, "viewport");
  v->update();
  QTest::qWait(30);
  return v->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
}

// Waits until spy has caught a signal, at most timeout_ms; true when it has.
inline bool waitForSignal(QSignalSpy& spy, int timeout_ms) {
  QElapsedTimer t;
  t.start();
  while (spy.isEmpty() && t.elapsed() < timeout_ms) QTest::qWait(20);
  return !spy.isEmpty();
}

// Answers the next modal dialog of type D the code under test opens (a QMessageBox's or
// QFileDialog's own event loop runs the timer).
template <class D>
void whenModal(std::function<void(D*)> answer) {
  auto* timer = new QTimer(qApp);
  timer->setInterval(20);
  QObject::connect(timer, &QTimer::timeout, timer, [timer, answer] {
    if (auto* d = qobject_cast<D*>(QApplication::activeModalWidget())) {
      timer->stop();
      timer->deleteLater();
      answer(d);
    }
  });
  timer->start();
}

// A 3 s simulated jetty (30 LiDAR scans at 10 Hz, sonar off) in a fresh scratch folder:
// small enough for a GUI test, and a real mission through the whole pipeline.
// azimuth_steps below the simulator's 4000 thins each scan (2000: ~50k returns).
inline std::filesystem::path tinyJettyMission(const std::string& scratch, std::uint64_t seed,
                                              int azimuth_steps = 4000) {
  const auto mission = wl::test::scratchDir(scratch) / "jetty3";
  wl::sim::SimOptions o;
  o.scene = "jetty";
  o.duration_s = 3;
  o.seed = seed;
  o.sonar = false;
  o.azimuth_steps = azimuth_steps;
  o.out = mission;
  wl::sim::simulateMission(o, wl::Progress::null());
  return mission;
}

// The real pipeline on mission into a fresh scratch folder (returned), thinned for a GUI
// test: dt_s between the map scans, a small Poisson depth.
inline std::filesystem::path reconstructForTest(const std::filesystem::path& mission,
                                                const std::string& scratch, double dt_s,
                                                int poisson_depth) {
  wl::ReconstructOptions r;
  r.input = mission;
  r.out_dir = wl::test::scratchDir(scratch);
  r.params.set("dt_s", dt_s);
  r.params.set("poisson_depth", poisson_depth);
  wl::reconstruct(r, wl::Progress::null());
  return r.out_dir;
}

}  // namespace wl::test::gui
