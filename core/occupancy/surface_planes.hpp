#pragma once
// Local surface planes of the dense cloud, for the occupancy update's grazing-ray rule
// (docs/occupancy.md "Grazing rays"). A ray that passes a surface at a grazing angle runs
// within a voxel of it for many voxels; OctoMap's update marks all of them free, and a
// surface seen only at grazing angles (a deck's underside from a kayak close to the
// water) is erased by the rays that graze it, its own hits included. The field holds,
// per cell, the plane fitted to all dense points of the cell (every scan together), at
// two scales: fine cells follow small parts, coarse ones give a plane where the fine
// cells hold too few points (a surface seen by few rays). Cells with too few points or
// no plane (an edge, a corner, clutter) have none.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <unordered_map>

namespace wl {

struct SurfacePlane {
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();  // unit, sign arbitrary
};

class SurfacePlaneField {
 public:
  struct Params {
    double fine_cell_m = 0.24;  // sides of the cells planes are fitted in
    double coarse_cell_m = 0.96;
    std::size_t min_points = 6;  // fewer points in a cell: no plane there
    double max_flatness = 0.2;   // smallest / middle eigenvalue above this: no plane
  };

  explicit SurfacePlaneField(const Params& p);

  // Accumulates points (map frame). Call for every scan, then finish().
  void add(std::span<const Eigen::Vector3f> points);
  // Fits the planes; add() must not be called afterwards.
  void finish();

  // The plane of p's fine cell, else of its coarse cell, else none. Thread-safe after
  // finish().
  const SurfacePlane* planeAt(const Eigen::Vector3f& p) const;

  std::size_t fineCells() const { return fine_.planes.size(); }
  std::size_t coarseCells() const { return coarse_.planes.size(); }
  const Params& params() const { return p_; }

 private:
  struct Moments {
    std::uint32_t n = 0;
    Eigen::Vector3d anchor = Eigen::Vector3d::Zero();  // first point: keeps the sums small
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  };
  struct Level {
    double inv_cell = 1;
    std::unordered_map<std::uint64_t, Moments> moments;
    std::unordered_map<std::uint64_t, SurfacePlane> planes;
    Eigen::Vector3i cellOf(const Eigen::Vector3f& p) const;
    static std::uint64_t keyOf(const Eigen::Vector3i& c);
    void add(const Eigen::Vector3f& q);
    void finish(std::size_t min_points, double max_flatness);
  };

  Params p_;
  Level fine_, coarse_;
};

}  // namespace wl
