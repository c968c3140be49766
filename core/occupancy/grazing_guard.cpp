#include "core/occupancy/grazing_guard.hpp"

#include <algorithm>

#include "core/occupancy/morton.hpp"

namespace wl::occupancy_detail {

GrazingGuard::GrazingGuard(const octomap::OcTree& tree, const SurfacePlaneField::Params& planes)
    : tree_(tree), field_(planes) {}

void GrazingGuard::add(std::span<const Eigen::Vector3f> points) {
  field_.add(points);
  for (const Eigen::Vector3f& q : points) {
    octomap::OcTreeKey key;
    if (q.allFinite() && tree_.coordToKeyChecked(octomap::point3d(q.x(), q.y(), q.z()), key))
      hit_codes_.push_back(mortonFromKey(key));
  }
  // Keep the list short on long missions: most hits repeat voxels already listed.
  if (hit_codes_.size() > (std::size_t{1} << 24)) {
    std::sort(hit_codes_.begin(), hit_codes_.end());
    hit_codes_.erase(std::unique(hit_codes_.begin(), hit_codes_.end()), hit_codes_.end());
  }
}

void GrazingGuard::finish() {
  field_.finish();
  std::sort(hit_codes_.begin(), hit_codes_.end());
  hit_codes_.erase(std::unique(hit_codes_.begin(), hit_codes_.end()), hit_codes_.end());
  VoxelBitmap::Writer writer(bits_);
  for (std::uint64_t code : hit_codes_) {
    const octomap::point3d c = tree_.keyToCoord(keyFromMorton(code));
    if (const SurfacePlane* plane = field_.planeAt(Eigen::Vector3f(c.x(), c.y(), c.z()))) {
      planes_.emplace(code, *plane);
      writer.insert(code);
    }
  }
  hit_codes_.clear();
  hit_codes_.shrink_to_fit();
}

nlohmann::json GrazingGuard::summary() const {
  return {{"plane_cells_fine", field_.fineCells()},
          {"plane_cells_coarse", field_.coarseCells()},
          {"guarded_voxels", guardedVoxels()}};
}

}  // namespace wl::occupancy_detail
