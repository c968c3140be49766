#pragma once
// PCD (Point Cloud Library format, v0.5-v0.7): DATA ascii, binary, binary_compressed.
// Reads fields x y z and optional intensity (any order, size, type, count; other fields
// ignored). Points with a non-finite x, y or z are dropped and counted (ReadStats).
#include <filesystem>

#include "core/geometry/point_cloud.hpp"
#include "core/io/read_stats.hpp"

namespace wl {

class MappedFile;

enum class PcdEncoding { Ascii, Binary, BinaryCompressed };

PointCloud readPcd(const std::filesystem::path& file);  // x y z [intensity]
PointCloud readPcd(const std::filesystem::path& file, ReadStats& stats);
PointCloud readPcd(const MappedFile& bytes, ReadStats& stats);  // a file or bytes in memory
// Writes x y z [intensity] [normal_x normal_y normal_z] as float32, atomically.
void writePcd(const std::filesystem::path& file, const PointCloud& c,
              PcdEncoding e = PcdEncoding::Binary);

}  // namespace wl
