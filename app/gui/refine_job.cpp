#include "app/gui/refine_job.hpp"

#include <QDeadlineTimer>
#include <QThread>
#include <chrono>
#include <optional>

#include "core/common/error.hpp"
#include "core/common/progress.hpp"
#include "core/pipeline/calibration_run.hpp"

namespace wl::gui {

struct RefineJob::Outcome {
  std::optional<sonar::CalibrationResult> result;
  bool cancelled = false;
  QString error;
};

RefineJob::RefineJob(QObject* parent) : QObject(parent) {}

RefineJob::~RefineJob() {
  if (thread_) {
    cancel();
    thread_->wait();
    delete thread_;
  }
}

bool RefineJob::start(const std::filesystem::path& result_dir, const sonar::Extrinsics& start) {
  if (thread_) return false;
  progress_ = std::make_shared<Progress>();
  outcome_ = std::make_shared<Outcome>();
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  // On the worker: at most ~20 updates a second, queued to the GUI thread.
  progress_->setCallback([this, last](const std::string&, double f, const std::string& msg) {
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::milliseconds(50) && f > 0.0 && f < 1.0) return;
    *last = now;
    QMetaObject::invokeMethod(
        this, [this, f, m = QString::fromStdString(msg)] { emit progressChanged(f, m); },
        Qt::QueuedConnection);
  });
  CalibrationRequest q;
  q.input = result_dir;
  q.start_extrinsics = start;
  q.start_clock_offset_s = start.clock_offset_s;
  auto progress = progress_;
  auto outcome = outcome_;
  thread_ = QThread::create([q = std::move(q), progress, outcome] {
    try {
      outcome->result = runCalibration(q, *progress).result;
    } catch (const CancelledError&) {
      outcome->cancelled = true;
    } catch (const std::exception& e) {
      outcome->error = QString::fromStdString(e.what());
    }
  });
  connect(thread_, &QThread::finished, this, &RefineJob::onWorkerDone);
  thread_->start();
  emit runningChanged(true);
  return true;
}

void RefineJob::cancel() {
  if (progress_) progress_->cancel();
}

bool RefineJob::wait(int timeout_ms) {
  if (!thread_) return true;
  return thread_->wait(QDeadlineTimer(timeout_ms));
}

void RefineJob::onWorkerDone() {
  if (!thread_) return;
  thread_->wait();
  thread_->deleteLater();
  thread_ = nullptr;
  const auto outcome = outcome_;
  emit runningChanged(false);
  if (outcome->cancelled)
    emit cancelled();
  else if (outcome->result)
    emit finished(*outcome->result);
  else
    emit failed(outcome->error);
}

}  // namespace wl::gui
