#include "app/gui/reconstruct_job.hpp"

#include <QDeadlineTimer>
#include <QMetaObject>
#include <QThread>
#include <algorithm>
#include <chrono>
#include <vector>

#include "core/common/error.hpp"
#include "core/common/progress.hpp"
#include "core/pipeline/demo.hpp"
#include "core/pipeline/pipeline.hpp"

namespace wl::gui {
namespace fs = std::filesystem;

struct ReconstructJob::Outcome {
  std::shared_ptr<const ReconstructionResult> result;
  QString error;
  bool cancelled = false;
};

namespace {

double nowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The stages this run goes through, in order, for one overall fraction.
std::vector<std::string> plannedStages(const ReconstructRequest& r) {
  std::vector<std::string> plan;
  if (r.demo && r.input.empty()) plan.push_back("simulate");
  const Pipeline pipeline;
  for (const auto& s : pipeline.stages())
    if (s->runsIn(r.mode, r.params)) plan.push_back(s->name());
  plan.push_back("load");
  return plan;
}

}  // namespace

ReconstructJob::ReconstructJob(QObject* parent) : QObject(parent) {}

ReconstructJob::~ReconstructJob() {
  if (!thread_) return;
  progress_->cancel();
  thread_->wait();
  delete thread_;
}

fs::path ReconstructJob::defaultOutputDir(const fs::path& input) {
  const fs::path abs = fs::absolute(input).lexically_normal();
  std::string name = abs.filename().string();
  if (name.empty()) name = abs.parent_path().filename().string();
  return demo::cacheDir() / "gui-results" /
         (name + "-" + hex64(fnv1a64(abs.string())).substr(0, 8));
}

bool ReconstructJob::start(ReconstructRequest request) {
  if (thread_) return false;
  progress_ = std::make_shared<Progress>();
  outcome_ = std::make_shared<Outcome>();
  const std::vector<std::string> plan = plannedStages(request);
  auto last_emit = std::make_shared<double>(0.0);
  // Runs on the worker: throttled to ~20 updates a second, queued to the GUI thread.
  progress_->setCallback([this, plan, last_emit](const std::string& stage, double f,
                                                 const std::string& msg) {
    auto it = std::find(plan.begin(), plan.end(), stage);
    const double index = it == plan.end() ? 0.0 : static_cast<double>(it - plan.begin());
    const double overall =
        std::clamp((index + std::clamp(f, 0.0, 1.0)) / static_cast<double>(plan.size()), 0.0, 1.0);
    const double t = nowS();
    if (t - *last_emit < 0.05 && f > 0.0 && f < 1.0) return;
    *last_emit = t;
    QMetaObject::invokeMethod(
        this,
        [this, overall, s = QString::fromStdString(stage), m = QString::fromStdString(msg)] {
          emit progressChanged(overall, s, m);
        },
        Qt::QueuedConnection);
  });

  auto progress = progress_;
  auto outcome = outcome_;
  thread_ = QThread::create([request = std::move(request), progress, outcome]() mutable {
    try {
      Progress& pr = *progress;
      if (request.demo && request.input.empty()) request.input = demo::ensureMission(pr);
      if (request.out_dir.empty())
        request.out_dir =
            request.demo ? demo::resultDir() : ReconstructJob::defaultOutputDir(request.input);
      ReconstructOptions o;
      o.input = request.input;
      o.out_dir = request.out_dir;
      o.mode = request.mode;
      o.params = request.params;
      const ReconstructResult run = Pipeline().run(o, pr);
      auto r = std::make_shared<ReconstructionResult>(
          loadReconstructionResult(o.out_dir, request.dense_budget, pr));
      r->input = o.input;
      r->stages = run.stages;
      outcome->result = std::move(r);
    } catch (const CancelledError&) {
      outcome->cancelled = true;
    } catch (const std::exception& e) {
      outcome->error = QString::fromStdString(e.what());
    }
  });
  connect(thread_, &QThread::finished, this, &ReconstructJob::onWorkerDone);
  thread_->start();
  emit runningChanged(true);
  return true;
}

void ReconstructJob::cancel() {
  if (progress_) progress_->cancel();
}

bool ReconstructJob::wait(int timeout_ms) {
  if (!thread_) return true;
  return thread_->wait(QDeadlineTimer(timeout_ms));
}

void ReconstructJob::onWorkerDone() {
  if (!thread_) return;
  thread_->wait();
  thread_->deleteLater();
  thread_ = nullptr;
  const auto outcome = outcome_;
  emit runningChanged(false);
  if (outcome->cancelled)
    emit cancelled();
  else if (outcome->result)
    emit finished(outcome->result);
  else
    emit failed(outcome->error);
}

}  // namespace wl::gui
