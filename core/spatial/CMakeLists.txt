# core/spatial: the nearest-neighbour queries every other module asks (point_index.hpp
# states them once): KdTree3f (nanoflann; nearest, k nearest, within a radius) and
# NearestTree3f (our own exact tree for the ICP correspondences; nearest, within).
waterline_core_module(spatial
  LIBS nanoflann::nanoflann Eigen3::Eigen)
