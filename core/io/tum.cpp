#include "core/io/tum.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "core/common/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/mapped_file.hpp"

namespace wl {

Trajectory readTum(const std::filesystem::path& file) {
  const MappedFile map(file);
  return readTum(map);
}

Trajectory readTum(const MappedFile& map) {
  const std::filesystem::path& file = map.path();
  Trajectory traj;
  std::uint64_t line_no = 0;
  for (std::size_t offset = 0; offset < map.size();) {
    ++line_no;
    const std::uint64_t line_offset = offset;
    const char* begin = map.data() + offset;
    const auto* eol = static_cast<const char*>(std::memchr(begin, '\n', map.size() - offset));
    const std::size_t len = eol ? static_cast<std::size_t>(eol - begin) : map.size() - offset;
    const std::string line(begin, len);
    offset += len + 1;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream ss(line);
    double v[8];
    for (int k = 0; k < 8; ++k) {
      if (!(ss >> v[k]))
        throw InputError(file,
                         "line " + std::to_string(line_no) +
                             ": expected 8 numbers \"t tx ty tz qx qy qz qw\", got " +
                             std::to_string(k),
                         line_offset, line_no);
      if (!std::isfinite(v[k]))
        throw InputError(file, "line " + std::to_string(line_no) + ": non-finite value",
                         line_offset, line_no);
    }
    std::string rest;
    if (ss >> rest && rest[0] != '#')
      throw InputError(file, "line " + std::to_string(line_no) + ": more than 8 values",
                       line_offset, line_no);
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    const double norm = q.norm();
    if (std::abs(norm - 1.0) > 1e-3)
      throw InputError(file,
                       "line " + std::to_string(line_no) +
                           ": quaternion is not unit length (norm " + std::to_string(norm) + ")",
                       line_offset, line_no);
    q.normalize();
    StampedPose sp;
    sp.t = v[0];
    sp.pose = Pose::Identity();
    sp.pose.linear() = q.toRotationMatrix();
    sp.pose.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    if (!traj.empty() && sp.t < traj.back().t)
      throw InputError(file, "line " + std::to_string(line_no) + ": timestamps go backwards",
                       line_offset, line_no);
    traj.push_back(sp);
  }
  return traj;
}

void writeTum(const std::filesystem::path& file, const Trajectory& t) {
  AtomicFile out(file);
  auto& os = out.stream();
  os << "# timestamp tx ty tz qx qy qz qw\n";
  char buf[256];
  for (const auto& sp : t) {
    const Eigen::Quaterniond q(sp.pose.rotation());
    const Eigen::Vector3d p = sp.pose.translation();
    std::snprintf(buf, sizeof buf, "%.9f %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", sp.t, p.x(), p.y(),
                  p.z(), q.x(), q.y(), q.z(), q.w());
    os << buf;
  }
  out.commit();
}

void writeTrajectoryCsv(const std::filesystem::path& file, const Trajectory& t) {
  AtomicFile out(file);
  auto& os = out.stream();
  os << "t_s,x_m,y_m,z_m,qx,qy,qz,qw,roll_deg,pitch_deg,yaw_deg\n";
  char buf[320];
  for (const auto& sp : t) {
    const Eigen::Quaterniond q(sp.pose.rotation());
    const Eigen::Vector3d p = sp.pose.translation();
    const Eigen::Vector3d rpy = rpyDegFromRotation(sp.pose.rotation());
    std::snprintf(buf, sizeof buf, "%.9f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6f,%.6f,%.6f\n", sp.t,
                  p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w(), rpy.x(), rpy.y(), rpy.z());
    os << buf;
  }
  out.commit();
}

}  // namespace wl
