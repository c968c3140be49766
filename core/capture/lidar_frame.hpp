#pragma once
// One revolution of a spinning LiDAR decoded from its packets (Velodyne, Ouster):
// every point keeps its own time, laser and return, so later stages can correct the
// motion within the sweep. Frame: x forward, y left, z up (the vendor's own frame
// turned so that azimuth 0 looks along +x; docs/formats.md "Packet captures").
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/geometry/point_cloud.hpp"

namespace wl::capture {

struct LidarFrame {
  std::uint64_t index = 0;                 // frame index in the capture, partial ones included
  std::vector<Eigen::Vector3f> points;     // metres; only measurements with a return
  std::vector<float> intensity;            // sensor units (Velodyne 0-255, Ouster reflectivity)
  std::vector<float> time_s;               // since start_s
  std::vector<std::uint16_t> laser;        // laser / beam index in the vendor's order
  std::vector<std::uint8_t> return_index;  // 0 first (strongest or last), 1 the second of a dual
  double start_s = 0, end_s = 0;           // capture clock of the first and last firing
  std::uint64_t first_packet = 0, last_packet = 0;  // capture packet indices
  std::uint64_t data_packets = 0;
  // Where a CaptureReader resumed at (CaptureOptions::resume_*) decodes this frame again
  // whole: the record of the last data packet before first_packet (0, 0: the start).
  std::uint64_t resume_offset = 0, resume_packet = 0;
  std::uint64_t measurements = 0;  // firing slots decoded, returns or not
  double azimuth_covered_deg = 0;  // span of the firings' azimuths
  bool complete = false;  // began and ended at the revolution's start (not cut by the capture)

  std::size_t size() const { return points.size(); }
  // Empties the frame, keeping the channels' memory.
  void clear();
  void reserve(std::size_t n);
  // A cloud with the points and intensities; timestamp_s = start_s.
  PointCloud toCloud() const;
};

}  // namespace wl::capture
