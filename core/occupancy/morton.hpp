#pragma once
// 48-bit Morton codes of OctoMap keys, ordered like a depth-first walk of the octree:
// the 3-bit digit for tree level l (l = 15 at the root's children, 0 at the voxels) is
// OcTreeBaseImpl::computeChildIdx(key, l) = x_l | y_l << 1 | z_l << 2. Sorting codes
// ascending therefore visits the voxels in the order octomap's leaf iterator would.
#include <octomap/OcTreeKey.h>

#include <cstdint>

namespace wl::occupancy_detail {

// Spreads the low 16 bits of v so that bit i lands on bit 3 i.
inline std::uint64_t spreadBits3(std::uint64_t v) {
  v &= 0xFFFFull;
  v = (v | (v << 16)) & 0x0000FF0000FFull;
  v = (v | (v << 8)) & 0x00F00F00F00Full;
  v = (v | (v << 4)) & 0x0C30C30C30C3ull;
  v = (v | (v << 2)) & 0x249249249249ull;
  return v;
}

inline std::uint64_t compactBits3(std::uint64_t v) {
  v &= 0x249249249249ull;
  v = (v | (v >> 2)) & 0x0C30C30C30C3ull;
  v = (v | (v >> 4)) & 0x00F00F00F00Full;
  v = (v | (v >> 8)) & 0x0000FF0000FFull;
  v = (v | (v >> 16)) & 0xFFFFull;
  return v;
}

inline std::uint64_t mortonFromKey(const octomap::OcTreeKey& k) {
  return spreadBits3(k[0]) | (spreadBits3(k[1]) << 1) | (spreadBits3(k[2]) << 2);
}

inline octomap::OcTreeKey keyFromMorton(std::uint64_t m) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(compactBits3(m)),
                            static_cast<octomap::key_type>(compactBits3(m >> 1)),
                            static_cast<octomap::key_type>(compactBits3(m >> 2)));
}

// Child index of the node at `depth` (0 = root) on the path to the voxel with code m.
inline unsigned childDigit(std::uint64_t m, unsigned depth, unsigned tree_depth = 16) {
  return static_cast<unsigned>((m >> (3 * (tree_depth - 1 - depth))) & 7u);
}

}  // namespace wl::occupancy_detail
