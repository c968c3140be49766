#pragma once
// KITTI Velodyne .bin: a flat array of float32 records x y z intensity (16 bytes each,
// little endian, no header). Non-finite points are dropped and counted.
#include <filesystem>

#include "core/geometry/point_cloud.hpp"
#include "core/io/read_stats.hpp"

namespace wl {

class MappedFile;

PointCloud readKittiBin(const std::filesystem::path& file);
PointCloud readKittiBin(const std::filesystem::path& file, ReadStats& stats);
PointCloud readKittiBin(const MappedFile& bytes, ReadStats& stats);  // a file or bytes in memory
// Intensity 0 when the cloud has none. Atomic.
void writeKittiBin(const std::filesystem::path& file, const PointCloud& c);

}  // namespace wl
