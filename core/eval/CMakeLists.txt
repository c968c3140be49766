# core/eval: trajectory error, reconstruction-to-truth surface distances and the
# characteristic-length ratios of the seed paper (docs/metrics.md defines each figure).
waterline_core_module(eval
  DEPS wl_spatial wl_io wl_geometry
  LIBS CGAL::CGAL TBB::tbb nlohmann_json::nlohmann_json)
