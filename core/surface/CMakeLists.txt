# core/surface: normals, the mesher input from the occupancy grid (mesher_input: surface
# voxels, the occupancy-filtered dense cloud, normals facing the sensors), ball pivoting
# (our own, parallel), screened Poisson (PCL's poisson4), mesh clean-up, point-to-mesh
# distances, and meshCloud() used by both the pipeline and `waterline-cli mesh`
# (docs/surface.md).
waterline_core_module(surface
  DEPS wl_occupancy wl_spatial wl_io wl_geometry
  LIBS TBB::tbb Eigen3::Eigen
  PRIVATE_LIBS pcl_common pcl_surface pcl_search pcl_kdtree CGAL::CGAL)
target_include_directories(wl_surface SYSTEM PRIVATE ${WATERLINE_PCL_INCLUDE_DIRS})
# The ball-pivoting inner loops are branch-free float code (sqrt of values clamped to
# >= 0, selects); without errno and trap semantics the compiler vectorises them. The
# file uses no CGAL, so the -frounding-math that CGAL adds is not needed here.
set_source_files_properties(bpa_front.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-fno-rounding-math")
