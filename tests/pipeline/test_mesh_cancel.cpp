// Cancelling the mesh stage of a reconstruction from another thread (GUI Cancel button,
// CLI SIGINT / SIGTERM handler), for both meshers and both mesher inputs, on the
// synthetic quay of tests/mapping: reconstruct() must throw CancelledError within a
// second of Progress::cancel(), and leave no mesh.ply, no report.json, no temporary
// file and no cache folder of the mesh stage behind.
//
// The upstream stages run once (initTestCase, mesher none) and are served from the
// cache afterwards, so each case starts at the mesh stage. The cancel is sent a fixed
// delay after the stage's mesher phase ("ball pivoting" / "poisson" in the progress
// message) or its input phase started; the parameters make those phases last seconds.
//
// Tolerance 1 s: every loop of the stage reports at least every ~0.1 s (docs/pipeline.md
// "Cancellation"); the measured latency is printed (a few ms to ~0.1 s on an idle
// machine); 10x covers a loaded 2-core CI machine. A loop without checks shows up as
// many seconds.
#include <QtTest/QtTest>
#include <chrono>
#include <condition_variable>
#include <future>
#include <mutex>
#include <thread>

#include "core/common/error.hpp"
#include "core/pipeline/pipeline.hpp"
#include "core/surface/poisson.hpp"
#include "tests/common/synthetic_scene.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

bool leftovers(const fs::path& dir, std::string& what) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.find(".tmp-") != std::string::npos || n.rfind("mesh-", 0) == 0 || n == "mesh.ply" ||
        n == "report.json") {
      what = e.path().string();
      return true;
    }
  }
  return false;
}

}  // namespace

class TestMeshCancel : public QObject {
  Q_OBJECT
  fs::path scans_, out_;

  ReconstructOptions options() const {
    ReconstructOptions o;
    o.input = scans_;
    o.out_dir = out_;
    o.mode = ReconstructMode::Offline;
    o.params.set("voxel_m", 0.05);
    o.params.set("dense_max_range_m", 12.0);
    o.params.set("max_range_m", 12.0);
    o.params.set("poisson_depth", 10);
    return o;
  }

  // Runs reconstruct() on a worker; when a progress report of stage "mesh" contains
  // `phase`, waits `delay` and cancels from this thread.
  void cancelCase(const std::string& mesher, const std::string& input, const std::string& phase,
                  std::chrono::milliseconds delay) {
    const QString what = QString::fromStdString(mesher + " / " + input + " / " + phase);
    ReconstructOptions o = options();
    o.params.set("mesher", mesher);
    o.params.set("mesh_input", input);
    if (mesher == "bpa") o.params.set("bpa_radii_m", nlohmann::json::array({0.1, 0.2}));
    Progress progress;
    std::mutex m;
    std::condition_variable cv;
    bool seen = false;
    progress.setCallback([&](const std::string& stage, double, const std::string& msg) {
      if (stage != "mesh" || msg.find(phase) == std::string::npos) return;
      std::lock_guard lock(m);
      if (!seen) {
        seen = true;
        cv.notify_all();
      }
    });
    bool cancelled = false, finished = false;
    std::string error;
    Clock::time_point t_end;
    auto worker = std::async(std::launch::async, [&] {
      try {
        reconstruct(o, progress);
        finished = true;
      } catch (const CancelledError&) {
        cancelled = true;
      } catch (const std::exception& e) {
        error = e.what();
      }
      t_end = Clock::now();
    });
    {
      std::unique_lock lock(m);
      cv.wait_for(lock, std::chrono::seconds(300), [&] { return seen; });
    }
    std::this_thread::sleep_for(delay);
    const auto t_cancel = Clock::now();
    progress.cancel();
    worker.wait();
    QVERIFY2(error.empty(), error.c_str());
    QVERIFY2(seen, qPrintable(what + ": phase not reached"));
    QVERIFY2(!finished, qPrintable(what + ": finished before the cancel"));
    QVERIFY(cancelled);
    const double s = std::chrono::duration<double>(t_end - t_cancel).count();
    qInfo("%s: CancelledError %.3f s after cancel()", qPrintable(what), s);
    QVERIFY2(s < 1.0, qPrintable(what + QString(": %1 s after cancel()").arg(s)));
    std::string left;
    QVERIFY2(!leftovers(out_, left), left.c_str());
  }

 private slots:
  void initTestCase() {
    scans_ = test::scratchDir("mesh_cancel_scans");
    out_ = test::scratchDir("mesh_cancel_out");
    test::writeSyntheticFolder(scans_, 41, {}, 60.0f);  // 5 used scans at dt = 1 s
    ReconstructOptions o = options();
    o.params.set("mesher", "none");
    reconstruct(o, Progress::null());
    fs::remove(out_ / "report.json");
  }

  void ballPivoting() {
    for (const std::string input : {"occupied_voxels", "filtered_dense"})
      cancelCase("bpa", input, "ball pivoting", std::chrono::milliseconds(100));
  }

  void filteredDenseInput() {
    cancelCase("bpa", "filtered_dense", "occupancy-filtered dense cloud",
               std::chrono::milliseconds(50));
  }

  void poisson() {
    for (const std::string input : {"occupied_voxels", "filtered_dense"})
      cancelCase("poisson", input, "Poisson solve", std::chrono::milliseconds(200));
    // Wait for the abandoned solves (PCL's cannot be interrupted) before the process ends.
    const auto t0 = Clock::now();
    while (poissonSolvesRunning() > 0 && Clock::now() - t0 < std::chrono::seconds(240))
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    QCOMPARE(poissonSolvesRunning(), std::size_t(0));
  }
};

QTEST_GUILESS_MAIN(TestMeshCancel)
#include "test_mesh_cancel.moc"
