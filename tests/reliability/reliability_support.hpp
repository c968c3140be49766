#pragma once
// Helpers shared by the reliability tests: a file's bytes, and the outputs of a result
// folder that must be the same bytes whatever happened to the run.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace wl::test {

inline const char* const kResultOutputs[] = {"trajectory.tum", "map.ply",       "dense.ply",
                                             "occupancy.bt",   "occupancy.ply", "mesh.ply"};

inline std::string readBytes(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace wl::test
