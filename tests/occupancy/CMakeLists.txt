# Occupancy tests: fusion against OctoMap's own insertPointCloud (synthetic and real
# scans), exports re-read independently, grid union against a voxel-wise reference.
waterline_test(test_occupancy_fusion SOURCES test_occupancy_fusion.cpp
  LIBS wl_occupancy wl_io LABELS occupancy real-data)
waterline_test(test_occupancy_export SOURCES test_occupancy_export.cpp
  LIBS wl_occupancy wl_io LABELS occupancy)
waterline_test(test_grid_union SOURCES test_grid_union.cpp
  LIBS wl_occupancy LABELS occupancy)
# Connected components of voxel sets (mesher input filter) against a brute-force reference.
waterline_test(test_occupancy_voxel_components SOURCES test_voxel_components.cpp
  LIBS wl_occupancy LABELS occupancy)
# The grazing rule of the fusion: a deck underside seen at grazing angles, against
# OctoMap's own update of the same scans.
waterline_test(test_occupancy_grazing SOURCES test_grazing_rule.cpp
  LIBS wl_occupancy LABELS occupancy)
