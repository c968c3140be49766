#include "core/common/progress.hpp"

#include "core/common/error.hpp"

namespace wl {

void Progress::update(std::uint64_t done, std::uint64_t total, const std::string& message) {
  checkCancelled();
  if (cb_) cb_(stage_, total ? static_cast<double>(done) / static_cast<double>(total) : 0.0, message);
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

}  // namespace wl
