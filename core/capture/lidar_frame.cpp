#include "core/capture/lidar_frame.hpp"

namespace wl::capture {

void LidarFrame::clear() {
  points.clear();
  intensity.clear();
  time_s.clear();
  laser.clear();
  return_index.clear();
  index = first_packet = last_packet = data_packets = measurements = 0;
  resume_offset = resume_packet = 0;
  start_s = end_s = azimuth_covered_deg = 0;
  complete = false;
}

void LidarFrame::reserve(std::size_t n) {
  points.reserve(n);
  intensity.reserve(n);
  time_s.reserve(n);
  laser.reserve(n);
  return_index.reserve(n);
}

PointCloud LidarFrame::toCloud() const {
  PointCloud c;
  c.points = points;
  c.intensity = intensity;
  c.timestamp_s = start_s;
  return c;
}

}  // namespace wl::capture
