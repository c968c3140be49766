# core/pipeline: the staged reconstruction (seed paper Algorithms 1-3): the one parameter
# table, stage caching, progress with cancellation, report.json, and the stages
# registration, dense, occupancy, occupancy_export, mesh (sonar plugs in through
# core/pipeline/stage.hpp and default_stages.cpp).
waterline_core_module(pipeline
  DEPS wl_eval wl_surface wl_occupancy wl_sonar wl_mapping wl_capture wl_io wl_registration wl_geometry wl_common wl_sim
  LIBS TBB::tbb nlohmann_json::nlohmann_json octomap octomath)
