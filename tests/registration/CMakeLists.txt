# Registration tests: voxel grid against pcl::VoxelGrid, the voxel map against brute
# force, ICP against known transforms (synthetic scenes), the Stanford bunny poses and
# PCL's bun0/bun4 pair.
waterline_test(test_voxel_grid SOURCES test_voxel_grid.cpp
  LIBS wl_registration wl_io pcl_common pcl_filters LABELS registration)
target_include_directories(test_voxel_grid SYSTEM PRIVATE ${WATERLINE_PCL_INCLUDE_DIRS})
waterline_test(test_voxel_map SOURCES test_voxel_map.cpp
  LIBS wl_registration LABELS registration)
waterline_test(test_nearest_cache SOURCES test_nearest_cache.cpp
  LIBS wl_registration LABELS registration)
waterline_test(test_icp SOURCES test_icp.cpp
  LIBS wl_registration LABELS registration)
waterline_test(test_icp_real_data SOURCES test_icp_real_data.cpp
  LIBS wl_registration wl_io LABELS registration real-data)
waterline_test(test_pose_graph SOURCES test_pose_graph.cpp
  LIBS wl_registration LABELS registration)
