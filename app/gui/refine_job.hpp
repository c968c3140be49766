#pragma once
// The Extrinsics dock's "Refine automatically": the sonar-to-LiDAR calibration
// (core/pipeline/calibration_run.hpp, as `waterline-cli calibrate RESULT` runs it) on a
// worker thread from the values shown, with progress and a cancel that stops it within
// the calibration's next progress report. The result arrives through finished().
#include <QObject>
#include <QString>
#include <filesystem>
#include <memory>

#include "core/sonar/calibration.hpp"

class QThread;

namespace wl {
class Progress;
}

namespace wl::gui {

class RefineJob : public QObject {
  Q_OBJECT
 public:
  explicit RefineJob(QObject* parent = nullptr);
  ~RefineJob() override;  // cancels and waits for the worker

  // Fits on a combined result folder from start (its clock offset included); false when
  // one is running.
  bool start(const std::filesystem::path& result_dir, const sonar::Extrinsics& start);
  void cancel();
  bool isRunning() const { return thread_ != nullptr; }
  bool wait(int timeout_ms);  // tests: blocks until the worker has ended

 signals:
  void progressChanged(double fraction, const QString& message);
  void finished(const wl::sonar::CalibrationResult& result);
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
