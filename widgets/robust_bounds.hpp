#pragma once
// Bounds for framing the view ("reset view", the --view presets) that ignore scattered
// outliers: a jetty's occupancy grid or dense cloud holds isolated water and spray
// returns tens of metres away (7 % of the voxels of the simulated 180 s jetty), and
// framing their full bounds shrinks the structure to a small part of the picture.
#include <Eigen/Core>
#include <vector>

#include "core/geometry/bounds.hpp"

namespace wl::widgets {

// The box between the (1 - share) / 2 and (1 + share) / 2 quantiles of the finite points
// on each axis, grown by pad times its size on every side and clipped to the points' full
// bounds. Fewer than 50 points: their full bounds. Invalid when there is no finite point.
Bounds3f robustBounds(const std::vector<Eigen::Vector3f>& points, double share = 0.96,
                      double pad = 0.05);

}  // namespace wl::widgets
