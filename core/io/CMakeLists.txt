# core/io: scan, trajectory, mesh, sonar-ping and mission file I/O (docs/formats.md).
# The PCD/PLY/KITTI readers are our own (faster than PCL's, errors with file + byte
# offset; see docs/formats.md "Which readers are ours and why"), so wl_io links no PCL.
# PCL's readers are the reference in tests/io and the peer in bench/io.
waterline_core_module(io
  DEPS wl_geometry
  LIBS nlohmann_json::nlohmann_json)
