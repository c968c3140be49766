# core/pipeline: the staged reconstruction (seed paper Algorithms 1-3): the one parameter
# table, stage caching, progress with cancellation, report.json. Later stages (occupancy,
# surface, sonar, eval) plug in through core/pipeline/stage.hpp and default_stages.cpp.
waterline_core_module(pipeline
  DEPS wl_mapping wl_io wl_registration wl_geometry wl_common wl_sim
  LIBS TBB::tbb nlohmann_json::nlohmann_json)
