#pragma once
#include <cstddef>
#include <future>
#include <map>

#include "core/io/scan_sequence.hpp"
#include "core/mapping/online_registration.hpp"

namespace wl {

// Prepared scans (Algorithm 1 line 3) by index, loaded on demand, with one asynchronous
// prefetch: tracking revisits a scan after registering one before it, so the last few
// are kept. A reference from get() stays valid until the next get().
class ScanCache {
 public:
  ScanCache(const ScanSequence& seq, const RegistrationParams& p) : seq_(seq), p_(p) {}
  ~ScanCache() {
    if (ahead_.valid()) ahead_.wait();  // never leave a task reading behind
  }
  const PreparedScan& get(std::size_t i) {
    if (auto it = kept_.find(i); it != kept_.end()) return it->second;
    PreparedScan s;
    if (ahead_.valid() && ahead_index_ == i) {
      s = ahead_.get();
    } else {
      if (ahead_.valid()) ahead_.wait();
      ahead_ = {};
      s = prepareScan(seq_.load(i), i, p_);
    }
    while (kept_.size() >= kKeep) kept_.erase(kept_.begin());
    return kept_.emplace(i, std::move(s)).first->second;
  }
  void prefetch(std::size_t i) {
    if (i >= seq_.size() || kept_.count(i) || (ahead_.valid() && ahead_index_ == i)) return;
    if (ahead_.valid()) return;  // one at a time
    ahead_index_ = i;
    ahead_ = std::async(std::launch::async, [this, i] { return prepareScan(seq_.load(i), i, p_); });
  }

 private:
  static constexpr std::size_t kKeep = 24;
  const ScanSequence& seq_;
  const RegistrationParams& p_;
  std::map<std::size_t, PreparedScan> kept_;
  std::future<PreparedScan> ahead_;
  std::size_t ahead_index_ = 0;
};

}  // namespace wl
