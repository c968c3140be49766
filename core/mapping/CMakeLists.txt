# core/mapping: Algorithm 1 (online merged map, every dt) and Algorithm 2 (dense cloud
# from the raw scans projected with the trajectory, streamed to disk) of the seed paper,
# with scan rejection (sky-looking scans, failed or implausible registrations).
waterline_core_module(mapping
  DEPS wl_registration wl_io wl_geometry wl_common
  LIBS TBB::tbb nlohmann_json::nlohmann_json)
