waterline_core_module(geometry SOURCES point_cloud.cpp pose.cpp mesh.cpp
  DEPS wl_common LIBS Eigen3::Eigen)
