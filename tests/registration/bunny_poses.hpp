#pragma once
// The Stanford bunny's published registration (data/bun.conf), shared by the tests and
// bench/registration. Convention checked numerically in stanford_bunny/PROVENANCE.txt:
// for a line "bmesh <file> tx ty tz qx qy qz qw", a scan point p maps into the bun000
// frame as p_ref = R(q)^T p + t (the conjugate quaternion).
#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "core/common/error.hpp"
#include "core/geometry/pose.hpp"

namespace wl::bunny {

// File name (e.g. "bun045.ply") -> scan-to-reference pose.
inline std::map<std::string, Pose> readBunConf(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "cannot open");
  std::map<std::string, Pose> poses;
  std::string line;
  std::uint64_t record = 0;
  while (std::getline(in, line)) {
    ++record;
    std::istringstream ls(line);
    std::string kind, name;
    double tx, ty, tz, qx, qy, qz, qw;
    if (!(ls >> kind) || kind != "bmesh") continue;
    if (!(ls >> name >> tx >> ty >> tz >> qx >> qy >> qz >> qw))
      throw InputError(file, "bmesh line needs: name tx ty tz qx qy qz qw", std::nullopt, record);
    Pose p = Pose::Identity();
    p.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix().transpose();
    p.translation() = Eigen::Vector3d(tx, ty, tz);
    poses[name] = p;
  }
  return poses;
}

}  // namespace wl::bunny
