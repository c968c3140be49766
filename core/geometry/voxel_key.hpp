#pragma once
// Integer cell keys of a regular grid anchored at the origin: cell (i,j,k) covers
// [i*s, (i+1)*s) x [j*s, (j+1)*s) x [k*s, (k+1)*s). Shared by the registration voxel grid
// and map, the mapping accumulator, the surface and evaluation thinning grids and the
// simulator's observed-surface set.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>

namespace wl {

using VoxelKey = Eigen::Vector3i;

// Keys are packed into 63 bits, 21 per axis, so every cell index must be within
// +-kVoxelKeyLimit (with s = 0.1 m that is +-104 km from the origin).
inline constexpr std::int32_t kVoxelKeyLimit = (1 << 20) - 1;

inline VoxelKey voxelKeyOf(const Eigen::Vector3f& p, float inv_cell_size) {
  return VoxelKey(static_cast<int>(std::floor(p.x() * inv_cell_size)),
                  static_cast<int>(std::floor(p.y() * inv_cell_size)),
                  static_cast<int>(std::floor(p.z() * inv_cell_size)));
}

inline bool voxelKeyInRange(const VoxelKey& k) { return k.cwiseAbs().maxCoeff() <= kVoxelKeyLimit; }

// Packs a key (each component within +-kVoxelKeyLimit) into one 64-bit integer whose
// order is lexicographic in (x, y, z).
inline std::uint64_t packVoxelKey(const VoxelKey& k) {
  constexpr std::int64_t off = std::int64_t{1} << 20;
  return (static_cast<std::uint64_t>(k.x() + off) << 42) |
         (static_cast<std::uint64_t>(k.y() + off) << 21) | static_cast<std::uint64_t>(k.z() + off);
}

inline VoxelKey unpackVoxelKey(std::uint64_t packed) {
  constexpr std::int64_t off = std::int64_t{1} << 20;
  constexpr std::uint64_t mask = (std::uint64_t{1} << 21) - 1;
  return VoxelKey(static_cast<int>(static_cast<std::int64_t>((packed >> 42) & mask) - off),
                  static_cast<int>(static_cast<std::int64_t>((packed >> 21) & mask) - off),
                  static_cast<int>(static_cast<std::int64_t>(packed & mask) - off));
}

// splitmix64 finaliser of a packed key: every output bit depends on every input bit, so
// the low bits can index an open-addressing table of 2^n slots.
inline std::uint64_t hashVoxelKey(std::uint64_t packed) {
  packed ^= packed >> 30;
  packed *= 0xBF58476D1CE4E5B9ull;
  packed ^= packed >> 27;
  packed *= 0x94D049BB133111EBull;
  return packed ^ (packed >> 31);
}

}  // namespace wl
