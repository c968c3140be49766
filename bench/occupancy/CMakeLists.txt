# OctoMap fusion: our parallel fusion against OctoMap's own OcTree::insertPointCloud on
# the same 10 M points (synthetic LiDAR scans from different origins), identical trees
# required; and the occupancy figure (VTK, offscreen) for docs/.
waterline_bench(bench_occupancy SOURCES bench_occupancy.cpp
  LIBS wl_occupancy CLI11::CLI11 TBB::tbb)
waterline_bench(render_occupancy SOURCES render_occupancy.cpp
  LIBS wl_occupancy wl_io CLI11::CLI11 ${WATERLINE_VTK_TARGETS})
