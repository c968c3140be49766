# Our ICP against pcl::IterativeClosestPoint and pcl::GeneralizedIterativeClosestPoint on
# identical inputs (bunny pairs, PCL's bun0/bun4, synthetic LiDAR scans): JSON results.
waterline_bench(bench_registration SOURCES bench_registration.cpp
  LIBS wl_registration wl_io pcl_common pcl_kdtree pcl_search pcl_registration CLI11::CLI11 TBB::tbb)
target_include_directories(bench_registration SYSTEM PRIVATE ${WATERLINE_PCL_INCLUDE_DIRS})

# Algorithm 1 on a simulated mission against its truth (docs/registration.md).
waterline_bench(bench_sim_registration SOURCES bench_sim_registration.cpp
  LIBS wl_pipeline wl_eval wl_mapping wl_io CLI11::CLI11)

# Convergence basin: our ICP and Open3D's point-to-plane ICP and GICP (basin_open3d.py,
# run with python3-open3d) from the same perturbed starts, simulated and bunny pairs.
waterline_bench(bench_basin SOURCES bench_basin.cpp basin_problems.cpp basin_methods.cpp
  basin_scoring.cpp
  LIBS wl_pipeline wl_mapping wl_registration wl_io CLI11::CLI11 TBB::tbb)
target_compile_definitions(bench_basin PRIVATE WATERLINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  WATERLINE_BINARY_DIR="${PROJECT_BINARY_DIR}")
