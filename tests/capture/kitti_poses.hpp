#pragma once
// The KITTI odometry pose file of the Ouster capture's folder (12 numbers per line: the
// row-major 3x4 [R|t] of each frame), read for the capture tests' reference poses.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/geometry/pose.hpp"

namespace wl::test::cap {

inline std::vector<Pose> kittiPoses(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<Pose> out;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    Pose p = Pose::Identity();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) ss >> p.matrix()(r, c);
    if (ss) out.push_back(p);
  }
  return out;
}

}  // namespace wl::test::cap
