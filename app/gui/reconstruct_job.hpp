#pragma once
// The Reconstruct action's background job: runs wl's staged pipeline (core/pipeline,
// Pipeline::run with ReconstructOptions) on a worker QThread, forwards its wl::Progress
// to the GUI thread, stops within a second on cancel() (wl::Progress::cancel; every stage
// calls update() often), then reads the run's output files back
// (loadReconstructionResult) and hands them to the GUI thread as one immutable
// ReconstructionResult.
//
// The job does no reconstruction work of its own. Re-running with changed parameters in
// the same output folder re-uses the pipeline's stage cache (OUT/.cache/<stage>-<hash>),
// so only the stages a changed parameter made stale run again (changing the occupancy
// threshold re-runs only the export, never ICP).
#include <QObject>
#include <QString>
#include <filesystem>
#include <memory>

#include "app/gui/reconstruction_result.hpp"
#include "core/pipeline/parameter_set.hpp"
#include "core/pipeline/stage.hpp"

class QThread;

namespace wl {
class Progress;
}

namespace wl::gui {

struct ReconstructRequest {
  std::filesystem::path input;  // mission or scan folder; may be empty with demo = true
  std::filesystem::path
      out_dir;  // empty: demo::resultDir() for the demo, else defaultOutputDir(input)
  ParameterSet params;
  ReconstructMode mode = ReconstructMode::Offline;
  bool demo = false;  // the demo mission (simulated first when input is empty)
  std::size_t dense_budget = kDenseDisplayBudget;  // dense points kept for display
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
  // Blocks until the worker has finished (tests); false on timeout. The finished /
  // failed / cancelled signal still arrives through the event loop.
  bool wait(int timeout_ms);

  // <cache>/gui-results/<input folder name>-<hash of its absolute path>.
  static std::filesystem::path defaultOutputDir(const std::filesystem::path& input);

 signals:
  // fraction: whole job 0..1; stage: "registration", "dense", "occupancy", ..., "load".
  void progressChanged(double fraction, const QString& stage, const QString& message);
  void finished(std::shared_ptr<const wl::gui::ReconstructionResult> result);
  void failed(const QString& message);
  void cancelled();
  void runningChanged(bool running);

 private:
  struct Outcome;
  void onWorkerDone();

  QThread* thread_ = nullptr;
  std::shared_ptr<Progress> progress_;
  std::shared_ptr<Outcome> outcome_;
};

}  // namespace wl::gui
