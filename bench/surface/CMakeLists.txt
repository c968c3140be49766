# Ball pivoting on 1 M points: ours against Open3D 0.16 (create_from_point_cloud_ball_pivoting,
# /usr/bin/python3) on the same points and radii; screened Poisson at depth 10: ours
# (PCL's poisson4) against Kazhdan's PoissonRecon (`colmap poisson_mesher`). JSON results
# in bench/results/surface.json. Peers: packaging/install-deps.sh --bench.
waterline_bench(bench_surface SOURCES bench_surface.cpp LIBS wl_surface wl_io CLI11::CLI11 TBB::tbb nlohmann_json::nlohmann_json)
target_compile_definitions(bench_surface PRIVATE WATERLINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Ball pivoting alone on a PLY cloud (perf profiling).
waterline_bench(bpa_profile SOURCES bpa_profile.cpp LIBS wl_surface wl_io CLI11::CLI11)
