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
// The same poses as CSV for spreadsheets and GIS tools: a header row
// "t_s,x_m,y_m,z_m,qx,qy,qz,qw,roll_deg,pitch_deg,yaw_deg" (R = Rz(yaw) Ry(pitch) Rx(roll)),
// one row per pose. Atomic.
void writeTrajectoryCsv(const std::filesystem::path& file, const Trajectory& t);

}  // namespace wl
