// Cancellation of meshCloud() from another thread (the GUI's Cancel button, the CLI's
// SIGINT handler): a cancel request made while normals, ball pivoting or the Poisson
// solve run must end the call with CancelledError within a second.
//
// The input is the case that used to ignore a cancel for tens of seconds: a dense,
// noisy cloud under a ball several times the sample spacing, where almost every seed
// attempt fails, so no triangle (and, before, no progress report) is made for a long
// time. Poisson: PCL's solver cannot be interrupted; the call must still return at once
// and the abandoned solve must end on its own.
//
// Tolerance 1 s: the code reports at least every ~0.1 s of work (32 pivots / seed
// attempts, 4096 normals, a 100 ms poll of the Poisson solve), so the idle-machine
// latency is a few ms to ~0.1 s; the 10x margin covers a loaded 2-core CI machine where
// the worker threads are descheduled. A regression (a loop without checks) shows up as
// seconds or minutes.
#include <QtTest/QtTest>
#include <chrono>
#include <condition_variable>
#include <future>
#include <mutex>
#include <random>
#include <thread>

#include "core/common/error.hpp"
#include "core/surface/mesher.hpp"
#include "core/surface/poisson.hpp"
#include "surface_samples.hpp"

using namespace wl;
using Clock = std::chrono::steady_clock;

namespace {

// n samples on a sphere of radius_m with Gaussian radial noise sigma_m (normals: exact,
// radially outward).
PointCloud noisySphere(std::size_t n, double radius_m, double sigma_m, unsigned seed) {
  PointCloud c = test::randomSphere(n, radius_m, seed);
  std::mt19937 rng(seed + 7);
  std::normal_distribution<double> noise(0.0, sigma_m);
  for (std::size_t i = 0; i < c.size(); ++i)
    c.points[i] = (c.points[i].cast<double>() * (1.0 + noise(rng) / radius_m)).cast<float>();
  return c;
}

struct CancelOutcome {
  bool cancelled = false;   // meshCloud threw CancelledError
  bool finished = false;    // meshCloud returned (the input was too small for the test)
  bool stage_seen = false;  // the stage to cancel in was reached
  double latency_s = -1;    // cancel() to the end of the call
  std::string other_error;
};

// Runs meshCloud on a worker thread; once the progress stage `stage` is reported, the
// test thread waits `delay` and calls cancel().
CancelOutcome cancelDuring(const PointCloud& cloud, const MeshParams& params,
                           const std::string& stage, std::chrono::milliseconds delay) {
  Progress progress;
  std::mutex m;
  std::condition_variable cv;
  bool seen = false;
  progress.setCallback([&](const std::string& s, double, const std::string&) {
    if (s != stage) return;
    std::lock_guard lock(m);
    if (!seen) {
      seen = true;
      cv.notify_all();
    }
  });
  CancelOutcome out;
  Clock::time_point t_end;
  auto worker = std::async(std::launch::async, [&] {
    try {
      meshCloud(cloud, params, progress);
      out.finished = true;
    } catch (const CancelledError&) {
      out.cancelled = true;
    } catch (const std::exception& e) {
      out.other_error = e.what();
    }
    t_end = Clock::now();
  });
  {
    std::unique_lock lock(m);
    cv.wait_for(lock, std::chrono::seconds(120), [&] { return seen; });
    out.stage_seen = seen;
  }
  std::this_thread::sleep_for(delay);
  const auto t_cancel = Clock::now();
  progress.cancel();
  worker.wait();
  out.latency_s = std::chrono::duration<double>(t_end - t_cancel).count();
  return out;
}

void checkCancelled(const CancelOutcome& o, const char* what) {
  QVERIFY2(o.other_error.empty(), o.other_error.c_str());
  QVERIFY2(o.stage_seen, what);
  QVERIFY2(!o.finished,
           qPrintable(QString("%1: finished before the cancel (input too small)").arg(what)));
  QVERIFY(o.cancelled);
  qInfo("%s: CancelledError %.3f s after cancel()", what, o.latency_s);
  QVERIFY2(o.latency_s < 1.0,
           qPrintable(QString("%1: %2 s after cancel()").arg(what).arg(o.latency_s)));
}

}  // namespace

class TestMeshCancel : public QObject {
  Q_OBJECT
  PointCloud cloud_;

 private slots:
  void initTestCase() {
    // 300k samples on 28 m^2: spacing ~1 cm; noise 1 cm; balls of 10 and 15 cm (like
    // the jetty's unthinned dense cloud under bpa_radii_m 0.1, 0.16, 0.24).
    cloud_ = noisySphere(300000, 1.5, 0.01, 3);
  }

  void ballPivotingDuringNormals() {
    MeshParams p;
    p.mesher = Mesher::BallPivoting;
    p.radii_m = {0.1, 0.15};
    p.reestimate_normals = true;
    p.viewpoint = Eigen::Vector3d(0, 0, 0);
    p.normals.k_neighbours = 64;  // a longer normals phase (64-NN PCA on 300k points)
    checkCancelled(cancelDuring(cloud_, p, "normals", std::chrono::milliseconds(20)), "normals");
  }

  void ballPivotingDuringPivoting() {
    MeshParams p;
    p.mesher = Mesher::BallPivoting;
    p.radii_m = {0.1, 0.15};
    for (int ms : {200, 1500})  // early in the block pass, and later on
      checkCancelled(cancelDuring(cloud_, p, "ball pivoting", std::chrono::milliseconds(ms)),
                     qPrintable(QString("ball pivoting +%1 ms").arg(ms)));
  }

  void poissonDuringSolve() {
    MeshParams p;
    p.mesher = Mesher::Poisson;
    p.poisson.depth = 9;
    p.poisson.density_trim_quantile = 0;  // as before MeshParams{} took the table's 0.05
    checkCancelled(cancelDuring(cloud_, p, "poisson", std::chrono::milliseconds(300)),
                   "poisson solve");
    // The abandoned solve ends on its own (depth 9 on 300k points: ~5-20 s here).
    const auto t0 = Clock::now();
    while (poissonSolvesRunning() > 0 && Clock::now() - t0 < std::chrono::seconds(240))
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    QCOMPARE(poissonSolvesRunning(), std::size_t(0));
  }

  void poissonAfterCancelWaitsAndRuns() {
    // A cancelled solve is left running; the next call waits for it, then meshes.
    const PointCloud small = test::fibonacciSphere(20000, 1.0);
    MeshParams big;
    big.mesher = Mesher::Poisson;
    big.poisson.depth = 9;
    big.poisson.density_trim_quantile = 0;
    checkCancelled(cancelDuring(cloud_, big, "poisson", std::chrono::milliseconds(300)),
                   "poisson solve");
    QVERIFY(poissonSolvesRunning() > 0);
    MeshParams p;
    p.mesher = Mesher::Poisson;
    p.poisson.depth = 6;
    p.poisson.density_trim_quantile = 0;
    bool waited = false;
    Progress progress([&](const std::string&, double f, const std::string& msg) {
      if (f < 0 && msg.find("waiting for a cancelled Poisson solve") != std::string::npos)
        waited = true;
    });
    const MeshResult r = meshCloud(small, p, progress);
    QVERIFY(waited);
    QVERIFY(r.mesh.faceCount() > 1000);
    QCOMPARE(poissonSolvesRunning(), std::size_t(0));
  }
};

QTEST_APPLESS_MAIN(TestMeshCancel)
#include "test_mesh_cancel.moc"
