#pragma once
// The dense cloud of Algorithm 2 (seed paper, lines 6-7) regenerated scan by scan from
// the scan files, for the stages that need every point together with the sensor origin
// of its scan (OctoMap fusion, the occupancy-filtered mesher input). Yields exactly the
// points StreamingPlyWriter::append writes into dense.ply, in the same order (both place
// them with core/mapping/project_scan.hpp), without ever holding the whole cloud: the
// next scan is read on another thread while the caller works on the current one.
#include <Eigen/Core>
#include <cstddef>
#include <future>
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/io/scan_sequence.hpp"

namespace wl {

struct DenseScan {
  std::size_t row = 0;                                 // row of the trajectory (dense.ply `scan`)
  std::size_t sequence_index = 0;                      // index in the ScanSequence
  std::vector<Eigen::Vector3f> points;                 // map frame, metres
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();  // sensor position, map frame
};

class DenseScanStream {
 public:
  // trajectory[k] is the pose of seq[indices[k]]; max_range_m as dense_max_range_m
  // (points farther from the sensor are left out; 0: no limit).
  DenseScanStream(const ScanSequence& seq, const Trajectory& trajectory,
                  const std::vector<std::size_t>& indices, double max_range_m);
  ~DenseScanStream();
  DenseScanStream(const DenseScanStream&) = delete;
  DenseScanStream& operator=(const DenseScanStream&) = delete;

  std::size_t size() const { return indices_.size(); }
  // The next scan; false after the last one.
  bool next(DenseScan& out);

 private:
  DenseScan load(std::size_t row) const;

  const ScanSequence& seq_;
  const Trajectory& trajectory_;
  const std::vector<std::size_t>& indices_;
  double max_range_m_;
  std::size_t next_row_ = 0;
  std::future<DenseScan> pending_;
};

// The points of one raw scan in the map frame, as dense.ply stores them (projectScan).
std::vector<Eigen::Vector3f> denseScanPoints(const PointCloud& raw, const Pose& pose,
                                             double max_range_m);

}  // namespace wl
