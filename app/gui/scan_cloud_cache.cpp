#include "app/gui/scan_cloud_cache.hpp"

namespace wl::gui {

void ScanCloudCache::reset() {
  cloud_.clear();
  valid_ = false;
  merged_ = skipped_ = 0;
}

ScanCloud ScanCloudCache::get(const ScanSequence& seq, std::size_t index, bool accumulate) {
  if (valid_ && index == index_ && accumulate == accumulated_) return {&cloud_, merged_, skipped_};
  const bool extend = valid_ && accumulated_ && accumulate && index > index_;
  valid_ = false;  // stays false if a load below throws
  if (!accumulate) {
    cloud_ = seq.load(index);
    merged_ = 1;
    skipped_ = 0;
  } else {
    std::size_t next = 0;
    if (extend) {
      next = index_ + 1;  // extend what is already merged
    } else {
      cloud_.clear();
      merged_ = skipped_ = 0;
    }
    for (std::size_t i = next; i <= index; ++i) {
      if (cloud_.size() >= max_points_) {
        ++skipped_;
        continue;
      }
      cloud_.append(seq.load(i));
      ++merged_;
    }
  }
  valid_ = true;
  index_ = index;
  accumulated_ = accumulate;
  return {&cloud_, merged_, skipped_};
}

}  // namespace wl::gui
