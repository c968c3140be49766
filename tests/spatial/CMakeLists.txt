# core/spatial: both point indices against brute force over the same points.
waterline_test(test_point_index SOURCES test_point_index.cpp
  LIBS wl_spatial LABELS spatial)
