#include "core/occupancy/occupancy_export.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.hpp"
#include "core/common/third_party_output.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/ply.hpp"
#include "core/occupancy/octree_key.hpp"

namespace wl {

namespace {

void checkThreshold(double threshold) {
  if (!std::isfinite(threshold) || threshold <= 0.0 || threshold >= 1.0)
    throw UsageError("occupancy: threshold must be a probability in (0, 1), got " +
                     std::to_string(threshold));
}

// Restores the tree's occupancy threshold on every exit path.
class ThresholdOverride {
 public:
  ThresholdOverride(octomap::OcTree& tree, double threshold)
      : tree_(tree), saved_(tree.getOccupancyThres()) {
    tree_.setOccupancyThres(threshold);
  }
  ~ThresholdOverride() { tree_.setOccupancyThres(saved_); }
  ThresholdOverride(const ThresholdOverride&) = delete;
  ThresholdOverride& operator=(const ThresholdOverride&) = delete;

 private:
  octomap::OcTree& tree_;
  double saved_;
};

Eigen::Vector3f centreOf(const octomap::OcTree& tree, const octomap::OcTreeKey& k) {
  return {static_cast<float>(tree.keyToCoord(k[0])), static_cast<float>(tree.keyToCoord(k[1])),
          static_cast<float>(tree.keyToCoord(k[2]))};
}

}  // namespace

OccupiedVoxels occupiedCentres(const octomap::OcTree& tree, double threshold) {
  checkThreshold(threshold);
  const float threshold_log = octomap::logodds(threshold);
  const unsigned max_depth = tree.getTreeDepth();
  OccupiedVoxels out;
  out.voxel_size_m = tree.getResolution();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const float log_odds = it->getLogOdds();
    if (log_odds < threshold_log) continue;
    const float p = static_cast<float>(octomap::probability(log_odds));
    forEachVoxelOfLeaf(it.getIndexKey(), it.getDepth(), max_depth,
                       [&](const octomap::OcTreeKey& k) {
                         out.centres.points.push_back(centreOf(tree, k));
                         out.probability.push_back(p);
                       });
  }
  return out;
}

void writeOccupancyPly(const std::filesystem::path& file, const OccupiedVoxels& voxels) {
  if (voxels.probability.size() != voxels.centres.size())
    throw UsageError("occupancy: " + std::to_string(voxels.centres.size()) + " centres but " +
                     std::to_string(voxels.probability.size()) + " probabilities");
  PlyCloudExtras extras;
  extras.float_props.emplace_back("probability", &voxels.probability);
  writePlyCloud(file, voxels.centres, extras);
}

void writeOccupancyBt(const std::filesystem::path& file, octomap::OcTree& tree, double threshold) {
  checkThreshold(threshold);
  ThresholdOverride override_threshold(tree, threshold);
  AtomicFile out(file);
  const ThirdPartyOutputScope third_party_output;  // OctoMap: "Writing N nodes ... done."
  if (!tree.writeBinaryConst(out.stream())) {
    out.throwIfWriteFailed();  // the reason when the disk refused
    throw Error("occupancy: OctoMap could not write " + file.string());
  }
  out.commit();
}

nlohmann::json toJson(const OccupiedVoxels& v) {
  double pmin = 1, pmax = 0, psum = 0;
  for (float p : v.probability) {
    pmin = std::min<double>(pmin, p);
    pmax = std::max<double>(pmax, p);
    psum += p;
  }
  const double s = v.voxel_size_m;
  nlohmann::json j = {
      {"occupied_voxels", v.centres.size()},
      {"occupied_volume_m3", double(v.centres.size()) * s * s * s},
      {"probability_min", v.probability.empty() ? 0.0 : pmin},
      {"probability_mean", v.probability.empty() ? 0.0 : psum / double(v.probability.size())},
      {"probability_max", pmax}};
  if (v.centres.hasSource()) {
    std::size_t count[3] = {0, 0, 0};
    for (std::uint8_t src : v.centres.source) ++count[std::min<std::uint8_t>(src, 2)];
    j["source_lidar_voxels"] = count[0];
    j["source_sonar_voxels"] = count[1];
    j["source_both_voxels"] = count[2];
  }
  return j;
}

}  // namespace wl
