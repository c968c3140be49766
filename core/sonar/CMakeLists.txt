# core/sonar: the imaging-sonar half of the method (seed paper Sec. 4.3, Algorithm 3;
# docs/sonar.md): the ping model, readers for the mission's pings and for real Oculus
# and ARIS data, detectors, polar-to-Cartesian geometry and placement through the
# trajectory. Qt-free like the rest of core.
waterline_core_module(sonar
  DEPS wl_io wl_geometry wl_common
  LIBS octomap octomath TBB::tbb Eigen3::Eigen nlohmann_json::nlohmann_json)
