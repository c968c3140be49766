#pragma once
// truth/observed.ply of a simulated mission (docs/formats.md): the truth surface points
// the sensors actually hit, structure frame (= the truth frame of structure.ply), one
// per 5 cm cube, with `source` 0 LiDAR / 1 sonar. evaluate uses them to split
// completeness into what the survey saw at all (observed_pct) and how much of that the
// reconstruction reproduces (mesh_completeness_observed_pct; docs/metrics.md).
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace wl {

struct ObservedPoints {
  std::vector<Eigen::Vector3f> points;
  std::size_t lidar = 0, sonar = 0;  // points per source
};

// Throws InputError naming the file and the byte offset (or record) when the file is not
// a PLY vertex cloud with x, y, z and `source`, is truncated, holds bytes after its last
// record, a non-finite coordinate or a source other than 0 or 1.
ObservedPoints readObservedPly(const std::filesystem::path& file);

}  // namespace wl
