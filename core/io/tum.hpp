#pragma once
// TUM RGB-D trajectory text format: one pose per line "t tx ty tz qx qy qz qw"
// (seconds, metres, unit quaternion w last); '#' starts a comment line.
#include <filesystem>

#include "core/geometry/pose.hpp"

namespace wl {

Trajectory readTum(const std::filesystem::path& file);
void writeTum(const std::filesystem::path& file, const Trajectory& t);  // atomic, %.9g

}  // namespace wl
