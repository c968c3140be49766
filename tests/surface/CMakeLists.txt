# core/surface: normals, ball pivoting, Poisson, clean-up, mesh exports.
set(_surface_libs wl_surface wl_io)
waterline_test(test_surface_normals SOURCES test_normals.cpp
  LIBS ${_surface_libs} pcl_common pcl_kdtree LABELS surface)
target_include_directories(test_surface_normals SYSTEM PRIVATE ${WATERLINE_PCL_INCLUDE_DIRS})
waterline_test(test_surface_ball_pivoting SOURCES test_ball_pivoting.cpp LIBS ${_surface_libs} LABELS surface TIMEOUT 600)
waterline_test(test_surface_poisson SOURCES test_poisson.cpp LIBS ${_surface_libs} LABELS surface TIMEOUT 600)
waterline_test(test_surface_cleanup SOURCES test_mesh_cleanup.cpp LIBS ${_surface_libs} LABELS surface)
waterline_test(test_surface_export SOURCES test_mesh_export.cpp LIBS ${_surface_libs} LABELS surface)
# The command line end to end (needs the waterline-cli target).
waterline_test(test_surface_cli SOURCES test_cli_mesh.cpp LIBS ${_surface_libs} Qt6::Core LABELS surface TIMEOUT 600)
add_dependencies(test_surface_cli waterline-cli)
# The ball-pivoting neighbour grid against brute force.
waterline_test(test_surface_point_grid SOURCES test_point_grid.cpp LIBS ${_surface_libs} LABELS surface)
# Cancelling meshCloud (normals, ball pivoting, Poisson) from another thread.
waterline_test(test_surface_mesh_cancel SOURCES test_mesh_cancel.cpp LIBS ${_surface_libs} LABELS surface TIMEOUT 600)
# The filtered_dense thinning (cell centroids) against brute force.
waterline_test(test_surface_cell_thinning SOURCES test_cell_thinning.cpp LIBS ${_surface_libs} LABELS surface)
# Per mesh vertex, the source of the nearest cloud point (the mesh stage's vertex `source`)
# against brute force, the cloud streamed from a PLY file.
waterline_test(test_surface_vertex_sources SOURCES test_vertex_sources.cpp LIBS ${_surface_libs} LABELS surface)
