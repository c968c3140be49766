#pragma once
// The truth surface the sensors actually observed (docs/formats.md, truth/observed.ply):
// the exact, noise-free hit points of the LiDAR returns written to the scan files and of
// the sonar rays that met the structure, in the structure frame (the frame of
// truth/structure.ply and truth/trajectory.tum), thinned to the first hit per
// cell_m cube. "First" is in call order; the simulator calls in scan order, then ray
// order, then sonar pings, so the set does not depend on the thread count.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/geometry/point_cloud.hpp"

namespace wl::sim {

class ObservedSurface {
 public:
  static constexpr double kDefaultCellM = 0.05;
  explicit ObservedSurface(double cell_m = kDefaultCellM);

  // Keeps p (structure frame) when its cell holds no earlier hit; returns whether kept.
  bool add(const Eigen::Vector3f& p, PointSource source);
  void add(const std::vector<Eigen::Vector3f>& points, PointSource source);

  double cellM() const { return cell_m_; }
  std::size_t size() const { return cloud_.size(); }
  std::uint64_t hitsSeen() const { return hits_seen_; }
  // points and source (0 LiDAR, 1 sonar), in the order they were kept.
  const PointCloud& cloud() const { return cloud_; }

  // Binary little-endian PLY: float x y z, uchar source; temporary file, then rename.
  void write(const std::filesystem::path& file) const;

 private:
  double cell_m_;
  double inv_cell_;
  // Occupied cells: open addressing with linear probing (power-of-two size, at most
  // half full; kEmpty never is a key), several times faster than std::unordered_set
  // for the ~10^8 lookups of a long mission.
  static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);
  bool insertCell(std::uint64_t key);
  std::vector<std::uint64_t> cells_;
  std::size_t cells_used_ = 0;
  // Direct-mapped cache of recently seen cells (32 KiB): consecutive firings of a laser
  // land in the same 5 cm cell several times, and such repeats are answered without
  // touching the big table. A cached key is always in cells_, so the result is the same.
  static constexpr std::size_t kRecent = 4096;
  std::vector<std::uint64_t> recent_;
  PointCloud cloud_;
  std::uint64_t hits_seen_ = 0;
};

}  // namespace wl::sim
