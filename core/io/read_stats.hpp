#pragma once
// What a cloud reader saw besides the points it returns: how many records the file
// held and how many were dropped because a coordinate was NaN or infinite.
#include <cstdint>
#include <string>

namespace wl {

struct ReadStats {
  std::uint64_t points_in_file = 0;      // records declared / present in the file
  std::uint64_t dropped_non_finite = 0;  // records skipped: x, y or z NaN or +-Inf
  std::string format;                    // e.g. "pcd binary_compressed", "ply ascii", "kitti bin"
};

}  // namespace wl
