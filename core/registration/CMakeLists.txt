# Registration: spatial sub-sampling (voxel grid), the hashed voxel map that is the
# registration target, and ICP (seed paper Sec. 4.1-4.2, Eq. (1)).
waterline_core_module(registration
  DEPS wl_geometry
  LIBS TBB::tbb nanoflann::nanoflann Eigen3::Eigen)
