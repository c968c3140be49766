#pragma once
// TUM RGB-D trajectory text format: one pose per line "t tx ty tz qx qy qz qw"
// (seconds, metres, unit quaternion w last); '#' starts a comment line.
#include <filesystem>

#include "core/geometry/pose.hpp"

namespace wl {

class MappedFile;

Trajectory readTum(const std::filesystem::path& file);
Trajectory readTum(const MappedFile& bytes);                            // a file or bytes in memory
void writeTum(const std::filesystem::path& file, const Trajectory& t);  // atomic, %.9g

}  // namespace wl
