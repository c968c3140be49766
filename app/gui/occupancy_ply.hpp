#pragma once
// Reads occupancy.ply (docs/contract.md: occupied voxel centres with vertex property
// `probability`) for the GUI's occupancy layer. core/io's cloud reader keeps only x y z,
// intensity, normals and source, so the probability channel is read here, with core/io's
// PLY header parser and the same scalar conversions. Any of PLY's three encodings.
#include <filesystem>
#include <vector>

#include "core/geometry/point_cloud.hpp"

namespace wl::gui {

struct OccupancyVoxels {
  PointCloud centres;              // voxel centres, metres, map frame
  std::vector<float> probability;  // P(occupied) per centre
};

// Throws wl::InputError (file, byte offset or record, what is wrong) when the file is
// not a PLY, lacks x / y / z / probability, is truncated, or holds a probability
// outside [0, 1] or a non-finite coordinate.
OccupancyVoxels readOccupancyPly(const std::filesystem::path& file);

}  // namespace wl::gui
