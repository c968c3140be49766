# core/io: scan, trajectory, mesh, sonar-ping and mission file I/O (docs/formats.md).
# Our own readers for PCD/PLY/KITTI (faster than PCL's and with file+offset errors);
# PCL's PCD I/O is linked privately only for the cross-check tests and the benchmark.
waterline_core_module(io
  DEPS wl_geometry
  LIBS nlohmann_json::nlohmann_json)
