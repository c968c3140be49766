#include "core/pipeline/dense_scans.hpp"

#include "core/common/error.hpp"
#include "core/mapping/project_scan.hpp"

namespace wl {

std::vector<Eigen::Vector3f> denseScanPoints(const PointCloud& raw, const Pose& pose,
                                             double max_range_m) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(raw.size());
  projectScan(raw, pose, max_range_m,
              [&](std::size_t, const Eigen::Vector3f& m) { out.push_back(m); });
  return out;
}

DenseScanStream::DenseScanStream(const ScanSequence& seq, const Trajectory& trajectory,
                                 const std::vector<std::size_t>& indices, double max_range_m)
    : seq_(seq), trajectory_(trajectory), indices_(indices), max_range_m_(max_range_m) {
  if (trajectory.size() != indices.size())
    throw UsageError("DenseScanStream: trajectory and scan indices differ in length");
  for (std::size_t i : indices)
    if (i >= seq.size())
      throw InputError(seq.root(), "registration refers to scan " + std::to_string(i) +
                                       " but the input holds " + std::to_string(seq.size()));
  if (!indices_.empty()) pending_ = std::async(std::launch::async, [this] { return load(0); });
}

DenseScanStream::~DenseScanStream() {
  if (pending_.valid()) pending_.wait();
}

DenseScan DenseScanStream::load(std::size_t row) const {
  DenseScan s;
  s.row = row;
  s.sequence_index = indices_[row];
  const Pose& pose = trajectory_[row].pose;
  s.points = denseScanPoints(seq_.load(s.sequence_index), pose, max_range_m_);
  s.origin_m = pose.translation();
  return s;
}

bool DenseScanStream::next(DenseScan& out) {
  if (next_row_ >= indices_.size()) return false;
  out = pending_.get();  // rethrows a read error of that scan
  ++next_row_;
  if (next_row_ < indices_.size())
    pending_ = std::async(std::launch::async, [this, r = next_row_] { return load(r); });
  return true;
}

}  // namespace wl
