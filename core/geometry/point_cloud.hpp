#pragma once
// Waterline's point cloud: structure of arrays, float coordinates in metres.
// Optional channels (intensity, normals, source) are either empty or have size().
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross() and transforms on points
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/geometry/bounds.hpp"

namespace wl {

enum class PointSource : std::uint8_t { Lidar = 0, Sonar = 1 };

struct PointCloud {
  std::vector<Eigen::Vector3f> points;   // metres, in the frame the producer documents
  std::vector<float> intensity;          // optional, sensor units (0..1 for simulated)
  std::vector<Eigen::Vector3f> normals;  // optional, unit length
  std::vector<std::uint8_t> source;      // optional, PointSource per point
  double timestamp_s = 0.0;              // acquisition start time of the scan

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool hasIntensity() const { return !intensity.empty(); }
  bool hasNormals() const { return !normals.empty(); }
  bool hasSource() const { return !source.empty(); }
  void reserve(std::size_t n);
  void clear();
  // Appends another cloud; channels present in only one side are filled with defaults.
  void append(const PointCloud& other);
  Bounds3f bounds() const;
  // Throws wl::Error if a channel's size disagrees with points.
  void checkConsistent() const;
};

}  // namespace wl
