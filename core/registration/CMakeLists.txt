# Registration: spatial sub-sampling (voxel grid), the hashed voxel map that is the
# registration target, ICP (seed paper Sec. 4.1-4.2, Eq. (1)), the attitude search, global
# alignment by features (PCL's FPFH and sample consensus) and the pose graph.
waterline_core_module(registration
  DEPS wl_spatial wl_geometry
  LIBS TBB::tbb Eigen3::Eigen
  PRIVATE_LIBS pcl_common pcl_features pcl_registration pcl_search pcl_kdtree pcl_filters
               pcl_sample_consensus)
target_include_directories(wl_registration SYSTEM PRIVATE ${WATERLINE_PCL_INCLUDE_DIRS})
