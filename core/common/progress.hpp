#pragma once
// Progress reporting and cooperative cancellation for every long job. A job calls
// progress.update(done, total) often (at least every ~100 ms of work); update() throws
// CancelledError once cancel() was requested, so a job stops within a second.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace wl {

class Progress {
 public:
  // stage: short name ("registration"); fraction in [0, 1]; message: free text.
  using Callback =
      std::function<void(const std::string& stage, double fraction, const std::string& message)>;
  Progress() = default;
  explicit Progress(Callback cb) : cb_(std::move(cb)) {}

  void setCallback(Callback cb) { cb_ = std::move(cb); }
  void setStage(std::string stage) { stage_ = std::move(stage); }
  const std::string& stage() const { return stage_; }

  // Reports done/total of the current stage; throws CancelledError when cancelled.
  void update(std::uint64_t done, std::uint64_t total, const std::string& message = {});
  void message(const std::string& message);

  void cancel() { cancelled_->store(true); }
  bool cancelled() const { return cancelled_->load(); }
  // Throws CancelledError if cancel() was called (from any thread).
  void checkCancelled() const;
  // Shared flag, e.g. for a SIGINT handler or a GUI Cancel button.
  std::shared_ptr<std::atomic<bool>> cancelFlag() const { return cancelled_; }
  // Makes this Progress use parent's cancel flag (a sub-progress that reports into its
  // parent through the callback): checkCancelled() / cancelled() then see parent's
  // cancel, also on worker threads that do not report.
  void shareCancellation(const Progress& parent) { cancelled_ = parent.cancelled_; }

  // A Progress that reports nothing and can still be cancelled.
  static Progress& null();

 private:
  Callback cb_;
  std::string stage_;
  std::shared_ptr<std::atomic<bool>> cancelled_ = std::make_shared<std::atomic<bool>>(false);
};

// One progress bar for a job of several phases (normals, mesher, writing, ...): each
// phase reports its own 0..1 into its band [lo, hi] of the outer bar, its stage name and
// message joined into the outer message. Cancellation: every report goes through the
// outer Progress, whose update() throws once cancel() was called, and checkCancelled() in
// a phase sees the outer cancel flag (also on worker threads that do not report).
class PhasedProgress {
 public:
  explicit PhasedProgress(Progress& outer);
  PhasedProgress(const PhasedProgress&) = delete;
  PhasedProgress& operator=(const PhasedProgress&) = delete;

  // Starts a phase (reports lo at once) and returns the Progress the phase reports into;
  // the same object each time, so one phase at a time.
  Progress& phase(double lo, double hi, const std::string& name);

 private:
  Progress& outer_;
  Progress inner_;
  double lo_ = 0, hi_ = 1;
};

}  // namespace wl
