#include "core/common/progress.hpp"

#include <algorithm>

#include "core/common/error.hpp"

namespace wl {

void Progress::update(std::uint64_t done, std::uint64_t total, const std::string& message) {
  checkCancelled();
  if (cb_)
    cb_(stage_, total ? static_cast<double>(done) / static_cast<double>(total) : 0.0, message);
}

void Progress::message(const std::string& message) {
  checkCancelled();
  if (cb_) cb_(stage_, -1.0, message);
}

void Progress::checkCancelled() const {
  if (cancelled_->load()) throw CancelledError();
}

Progress& Progress::null() {
  thread_local Progress p;
  return p;
}

PhasedProgress::PhasedProgress(Progress& outer)
    : outer_(outer), inner_([this](const std::string& stage, double f, const std::string& msg) {
        const std::string text = msg.empty() ? stage : stage + ": " + msg;
        if (f < 0) {
          outer_.message(text);
          return;
        }
        outer_.update(static_cast<std::uint64_t>((lo_ + (hi_ - lo_) * std::min(f, 1.0)) * 1000),
                      1000, text);
      }) {
  inner_.shareCancellation(outer_);
}

Progress& PhasedProgress::phase(double lo, double hi, const std::string& name) {
  lo_ = lo;
  hi_ = hi;
  inner_.setStage(name);
  outer_.update(static_cast<std::uint64_t>(lo * 1000), 1000, name);
  return inner_;
}

}  // namespace wl
