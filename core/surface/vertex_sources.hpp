#pragma once
// Per mesh vertex, the source (PointSource: 0 LiDAR, 1 sonar) of the nearest input point:
// mesh.ply's vertex property `source` in combined mode, so a view colours the
// parts above and below the water apart. The cloud (dense.ply) is fed chunk by chunk and
// never held whole: the vertices are hashed in cells of radius_m, and each point updates
// the best candidate of the vertices in its cell and the 26 around it. A vertex whose best
// point lies within radius_m has its exact nearest point (every point that near is in those
// cells); the others are resolved by another pass over the cloud with twice the radius,
// up to max_passes passes (then the best candidate found, or LiDAR without one, counted
// as unresolved).
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <span>
#include <vector>

#include "core/common/progress.hpp"
#include "core/geometry/point_cloud.hpp"

namespace wl {

struct VertexSourceStats {
  std::size_t vertices = 0, sonar_vertices = 0;
  std::size_t passes = 0;      // passes over the cloud
  std::size_t unresolved = 0;  // no point within the last pass's radius
  double final_radius_m = 0;   // the last pass's radius
  std::uint64_t points = 0;    // points of the cloud (one pass)
};
// vertex_source_passes, vertex_source_unresolved, sonar_vertices, ... (report.json).
nlohmann::json toJson(const VertexSourceStats& s);

// One pass over the cloud: calls `feed` with a function that takes every chunk (points with
// their source channel; a chunk without one counts as LiDAR).
using CloudPass = std::function<void(const std::function<void(const PointCloud&)>& feed)>;

// vertex_source of the vertices (PointSource per vertex). radius_m > 0.
std::vector<std::uint8_t> nearestPointSources(std::span<const Eigen::Vector3f> vertices,
                                              const CloudPass& pass, double radius_m,
                                              VertexSourceStats& stats, int max_passes = 4,
                                              const Progress& progress = Progress::null());

}  // namespace wl
