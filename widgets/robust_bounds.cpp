#include "widgets/robust_bounds.hpp"

#include <algorithm>
#include <cmath>

namespace wl::widgets {
namespace {
constexpr std::size_t kMinPointsForQuantiles = 50;

// The q-quantile (nearest rank) of values; reorders them.
float quantileOf(std::vector<float>& values, double q) {
  const auto k =
      static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace

Bounds3f robustBounds(const std::vector<Eigen::Vector3f>& points, double share, double pad) {
  Bounds3f full;
  std::size_t finite = 0;
  for (const auto& p : points)
    if (p.allFinite()) full.extend(p), ++finite;
  if (finite < kMinPointsForQuantiles) return full;
  Bounds3f box;
  std::vector<float> axis;
  axis.reserve(finite);
  for (int a = 0; a < 3; ++a) {
    axis.clear();
    for (const auto& p : points)
      if (p.allFinite()) axis.push_back(p[a]);
    const float lo = quantileOf(axis, (1.0 - share) / 2), hi = quantileOf(axis, (1.0 + share) / 2);
    const auto grow = static_cast<float>(pad * (hi - lo));
    box.min[a] = std::max(full.min[a], lo - grow);
    box.max[a] = std::min(full.max[a], hi + grow);
  }
  return box;
}

}  // namespace wl::widgets
