#include "core/surface/vertex_sources.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "core/common/error.hpp"

namespace wl {
namespace {

// Cells of one pass: the vertices still open, sorted by cell, and each cell's range.
class VertexCells {
 public:
  VertexCells(std::span<const Eigen::Vector3f> vertices, const std::vector<std::uint32_t>& open,
              double cell_m)
      : inv_(1.0 / cell_m), order_(open) {
    std::vector<std::uint64_t> keys(vertices.size());
    for (std::uint32_t v : order_) keys[v] = key(vertices[v]);
    std::sort(order_.begin(), order_.end(),
              [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
    for (std::size_t i = 0; i < order_.size();) {
      std::size_t j = i;
      while (j < order_.size() && keys[order_[j]] == keys[order_[i]]) ++j;
      cells_.emplace(keys[order_[i]], std::pair<std::uint32_t, std::uint32_t>(i, j));
      i = j;
    }
  }
  // Calls f(vertex) for every open vertex in the 27 cells around p.
  template <class F>
  void around(const Eigen::Vector3f& p, F&& f) const {
    const std::int64_t c[3] = {cell(p.x()), cell(p.y()), cell(p.z())};
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find(pack(c[0] + dx, c[1] + dy, c[2] + dz));
          if (it == cells_.end()) continue;
          for (std::uint32_t i = it->second.first; i < it->second.second; ++i) f(order_[i]);
        }
  }

 private:
  std::int64_t cell(float v) const { return static_cast<std::int64_t>(std::floor(v * inv_)); }
  static std::uint64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
    constexpr std::int64_t kOff = 1 << 20, kMask = (1 << 21) - 1;
    return std::uint64_t((x + kOff) & kMask) | (std::uint64_t((y + kOff) & kMask) << 21) |
           (std::uint64_t((z + kOff) & kMask) << 42);
  }
  std::uint64_t key(const Eigen::Vector3f& p) const {
    return pack(cell(p.x()), cell(p.y()), cell(p.z()));
  }
  double inv_;
  std::vector<std::uint32_t> order_;
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> cells_;
};

}  // namespace

nlohmann::json toJson(const VertexSourceStats& s) {
  return {{"sonar_vertices", s.sonar_vertices},
          {"vertex_source_passes", s.passes},
          {"vertex_source_unresolved", s.unresolved},
          {"vertex_source_radius_m", s.final_radius_m}};
}

std::vector<std::uint8_t> nearestPointSources(std::span<const Eigen::Vector3f> vertices,
                                              const CloudPass& pass, double radius_m,
                                              VertexSourceStats& stats, int max_passes,
                                              const Progress& progress) {
  if (!(radius_m > 0)) throw UsageError("vertex sources: the radius must be positive");
  if (vertices.size() >= std::numeric_limits<std::uint32_t>::max())
    throw UsageError("vertex sources: too many vertices");
  stats = {};
  stats.vertices = vertices.size();
  std::vector<std::uint8_t> source(vertices.size(), 0);
  std::vector<float> best_d2(vertices.size(), std::numeric_limits<float>::infinity());
  std::vector<std::uint32_t> open(vertices.size());
  for (std::uint32_t i = 0; i < open.size(); ++i) open[i] = i;
  double r = radius_m;
  for (int k = 0; k < max_passes && !open.empty(); ++k, r *= 2) {
    const VertexCells cells(vertices, open, r);
    stats.points = 0;
    pass([&](const PointCloud& chunk) {
      progress.checkCancelled();
      for (std::size_t i = 0; i < chunk.size(); ++i) {
        const Eigen::Vector3f& p = chunk.points[i];
        if (!p.allFinite()) continue;
        const std::uint8_t s = chunk.hasSource() ? chunk.source[i] : 0;
        cells.around(p, [&](std::uint32_t v) {
          const float d2 = (vertices[v] - p).squaredNorm();
          if (d2 < best_d2[v]) best_d2[v] = d2, source[v] = s;
        });
      }
      stats.points += chunk.size();
    });
    ++stats.passes;
    stats.final_radius_m = r;
    const auto r2 = static_cast<float>(r * r);
    std::erase_if(open, [&](std::uint32_t v) { return best_d2[v] <= r2; });
  }
  stats.unresolved = open.size();
  stats.sonar_vertices = static_cast<std::size_t>(std::count(source.begin(), source.end(), 1));
  return source;
}

}  // namespace wl
