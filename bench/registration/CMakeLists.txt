# Our ICP against pcl::IterativeClosestPoint and pcl::GeneralizedIterativeClosestPoint on
# identical inputs (bunny pairs, PCL's bun0/bun4, synthetic LiDAR scans): JSON results.
waterline_bench(bench_registration SOURCES bench_registration.cpp
  LIBS wl_registration wl_io pcl_common pcl_kdtree pcl_search pcl_registration CLI11::CLI11 TBB::tbb)
target_include_directories(bench_registration SYSTEM PRIVATE ${WATERLINE_PCL_INCLUDE_DIRS})

# Algorithm 1 on a simulated mission against its truth (issue 4 accuracy/speed figures).
waterline_bench(bench_sim_registration SOURCES bench_sim_registration.cpp
  LIBS wl_pipeline wl_eval wl_mapping wl_io CLI11::CLI11)
