#include "core/capture/lidar_frame.hpp"

namespace wl::capture {

PointCloud LidarFrame::toCloud() const {
  PointCloud c;
  c.points = points;
  c.intensity = intensity;
  c.timestamp_s = start_s;
  return c;
}

}  // namespace wl::capture
