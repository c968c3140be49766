#pragma once
// A result folder holding only a known occupancy grid, for GUI tests of the occupancy
// layer: nx x ny x nz voxels of 0.1 m from the origin, P rising linearly from 0.5 to 0.97
// along x (the range of an export at threshold 0.5 with OctoMap's clamp_max 0.971),
// written by core/occupancy's own writer, and a report.json naming voxel_m and the
// threshold as the pipeline's does. Returns the voxels written.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/occupancy/occupancy_export.hpp"

namespace wl::test {

inline OccupiedVoxels writeOccupancyRampResult(const std::filesystem::path& dir, int nx, int ny,
                                               int nz) {
  OccupiedVoxels v;
  v.voxel_size_m = 0.1;
  for (int x = 0; x < nx; ++x)
    for (int y = 0; y < ny; ++y)
      for (int z = 0; z < nz; ++z) {
        v.centres.points.emplace_back(0.1f * x, 0.1f * y, 0.1f * z);
        v.probability.push_back(0.5f + 0.47f * static_cast<float>(x) / static_cast<float>(nx - 1));
      }
  writeOccupancyPly(dir / "occupancy.ply", v);
  std::ofstream(dir / "report.json")
      << nlohmann::json{{"parameters", {{"voxel_m", 0.1}, {"occupancy_threshold", 0.5}}}}.dump();
  return v;  // what was written, for reference counts
}

}  // namespace wl::test
