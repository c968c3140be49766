#include "core/occupancy/voxel_components.hpp"

#include <algorithm>
#include <numeric>
#include <string>
#include <unordered_map>

#include "core/common/error.hpp"

namespace wl {
namespace {

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t a) {
    while (parent[a] != a) {
      parent[a] = parent[parent[a]];  // path halving
      a = parent[a];
    }
    return a;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace

VoxelComponents voxelComponents(const std::vector<std::uint64_t>& keys, int reach,
                                const Progress& progress) {
  if (reach < 1)
    throw UsageError("voxelComponents: reach must be at least 1, got " + std::to_string(reach));
  const std::size_t n = keys.size();
  std::unordered_map<std::uint64_t, std::uint32_t> index;
  index.reserve(n);
  UnionFind uf(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto [it, inserted] = index.try_emplace(keys[i], static_cast<std::uint32_t>(i));
    if (!inserted) uf.unite(it->second, static_cast<std::uint32_t>(i));
  }
  // The offsets (dx, dy, dz) that come "after" (0, 0, 0) in lexicographic order:
  // together with their opposites they are the whole neighbourhood.
  const int r = reach;
  for (std::size_t i = 0; i < n; ++i) {
    if ((i & 0x1FFF) == 0) progress.checkCancelled();  // 8192 voxels: ~1-30 ms (reach 1-3)
    std::uint16_t kx, ky, kz;
    unpackOcTreeKey(keys[i], kx, ky, kz);
    const int x = kx, y = ky, z = kz;
    for (int dx = 0; dx <= r; ++dx)
      for (int dy = -r; dy <= r; ++dy)
        for (int dz = -r; dz <= r; ++dz) {
          if (dx == 0 && (dy < 0 || (dy == 0 && dz <= 0))) continue;
          const int nx = x + dx, ny = y + dy, nz = z + dz;
          if (nx > 0xFFFF || ny < 0 || ny > 0xFFFF || nz < 0 || nz > 0xFFFF) continue;
          const auto it =
              index.find(packOcTreeKey(std::uint16_t(nx), std::uint16_t(ny), std::uint16_t(nz)));
          if (it != index.end()) uf.unite(static_cast<std::uint32_t>(i), it->second);
        }
  }
  VoxelComponents c;
  c.label.resize(n);
  std::unordered_map<std::uint32_t, std::uint32_t> root_label;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t root = uf.find(static_cast<std::uint32_t>(i));
    auto [it, inserted] =
        root_label.try_emplace(root, static_cast<std::uint32_t>(c.component_size.size()));
    if (inserted) c.component_size.push_back(0);
    c.label[i] = it->second;
    ++c.component_size[it->second];
  }
  return c;
}

std::size_t keepLargeComponents(const std::vector<std::uint64_t>& keys, std::size_t min_voxels,
                                int reach, std::vector<char>& keep, const Progress& progress) {
  keep.assign(keys.size(), 1);
  if (min_voxels <= 1) return 0;
  const VoxelComponents c = voxelComponents(keys, reach, progress);
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (c.component_size[c.label[i]] < min_voxels) {
      keep[i] = 0;
      ++dropped;
    }
  return dropped;
}

}  // namespace wl
