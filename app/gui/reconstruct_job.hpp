#pragma once
// The Reconstruct action's background job: runs wl's staged pipeline (core/pipeline) on a
// worker QThread, reports progress to the GUI thread, stops within a second on cancel()
// (wl::Progress::cancel; every stage calls update() often), and hands the results back to
// the GUI thread as one immutable ReconstructionResult.
//
// Re-running with changed parameters re-uses the pipeline's stage cache in the output
// folder (OUT/.cache/<stage>-<hash>), so only the stages a changed parameter made stale
// run again. Until the pipeline has occupancy and mesh stages of its own, the job fuses
// the registered scans into an OctoMap grid (core/occupancy) and meshes the occupied
// voxels (core/surface) itself, cached in memory under the same kind of key (upstream
// stage hash + the stage's parameters), so changing the mesher does not re-fuse and
// changing the occupied threshold only re-filters (and re-meshes).
#include <QObject>
#include <QString>
#include <QThread>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "core/geometry/mesh.hpp"
#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"
#include "core/mapping/scan_record.hpp"
#include "core/pipeline/parameter_set.hpp"
#include "core/pipeline/stage.hpp"

namespace wl {
class Progress;
}

namespace wl::gui {

struct ReconstructRequest {
  std::filesystem::path input;    // mission or scan folder; empty with demo = true
  std::filesystem::path out_dir;  // empty: defaultOutputDir(input)
  ParameterSet params;
  ReconstructMode mode = ReconstructMode::Offline;
  bool demo = false;              // simulate the demo mission first (wl::demo) when needed
};

// What the viewport shows of one reconstruction.
struct ReconstructionResult {
  std::filesystem::path input, out_dir;
  Trajectory trajectory;               // one pose per used scan (map frame)
  std::vector<ScanRecord> rejected;    // scans the registration rejected, with reasons
  Trajectory rejected_poses;           // where they were (interpolated at their time)
  PointCloud map, dense;               // merged map; dense cloud (offline modes)
  PointCloud occupancy_centres;        // voxels with P >= occupancy_floor
  std::vector<float> occupancy_probability;
  double voxel_size_m = 0;
  double occupancy_floor = 0;          // lowest P delivered (the threshold slider's floor)
  double occupancy_threshold = 0.5;    // the parameter's value
  std::optional<TriangleMesh> mesh;
  std::vector<StageRecord> stages;     // pipeline stages, then occupancy / mesh (cached = re-used)
  nlohmann::json report;

  // trajectory and rejected_poses merged in time order; *marked = indices of the rejected.
  Trajectory trajectoryWithRejected(std::vector<std::size_t>* marked) const;
  bool ran(const std::string& stage) const;  // the stage ran (not served from cache)
};

class ReconstructJob : public QObject {
  Q_OBJECT
 public:
  explicit ReconstructJob(QObject* parent = nullptr);
  ~ReconstructJob() override;  // cancels and waits for the worker

  // Starts the job; false when one is already running.
  bool start(ReconstructRequest request);
  void cancel();
  bool isRunning() const { return thread_ != nullptr; }
  // Blocks until the worker has finished (tests); false on timeout.
  bool wait(int timeout_ms);

  // <cache>/gui-results/<input folder name>-<hash of its absolute path>.
  static std::filesystem::path defaultOutputDir(const std::filesystem::path& input);

 signals:
  // fraction: whole job 0..1; stage: "registration", "dense", "occupancy", ...
  void progressChanged(double fraction, const QString& stage, const QString& message);
  void finished(std::shared_ptr<const wl::gui::ReconstructionResult> result);
  void failed(const QString& message);
  void cancelled();
  void runningChanged(bool running);

 private:
  struct Caches;
  struct Outcome;
  void onWorkerDone();

  QThread* thread_ = nullptr;
  std::shared_ptr<Progress> progress_;
  std::shared_ptr<Caches> caches_;  // GUI-side occupancy / mesh results (worker-only while running)
  std::shared_ptr<Outcome> outcome_;
};

}  // namespace wl::gui
