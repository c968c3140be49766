#pragma once
// What the viewport shows for a scan index: that scan, or scans 0..index merged
// ("accumulate"). Keeps the last result and extends an accumulation incrementally when
// the index moves forward, so scrubbing forward reads each file once. Accumulation stops
// at max_points (the rest is reported as skipped) to bound memory.
#include <cstddef>

#include "core/geometry/point_cloud.hpp"
#include "core/io/scan_sequence.hpp"

namespace wl::gui {

struct ScanCloud {
  const PointCloud* cloud = nullptr;  // owned by the cache, valid until the next call
  std::size_t scans_merged = 0;
  std::size_t scans_skipped = 0;  // accumulation past max_points
};

class ScanCloudCache {
 public:
  explicit ScanCloudCache(std::size_t max_points = 20'000'000) : max_points_(max_points) {}
  void reset();
  // Throws what ScanSequence::load throws (wl::InputError on a bad file).
  ScanCloud get(const ScanSequence& seq, std::size_t index, bool accumulate);

 private:
  std::size_t max_points_;
  PointCloud cloud_;
  bool valid_ = false, accumulated_ = false;
  std::size_t index_ = 0, merged_ = 0, skipped_ = 0;
};

}  // namespace wl::gui
