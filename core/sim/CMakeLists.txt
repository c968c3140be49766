# core/sim: synthetic marine missions with ground truth (scenes, sea state, vehicle,
# HDL-64E LiDAR and MB2250 sonar models, mission writer). Ray casting with Embree 3.
waterline_core_module(sim
  DEPS wl_io wl_geometry wl_sonar
  LIBS embree TBB::tbb Eigen3::Eigen nlohmann_json::nlohmann_json)
