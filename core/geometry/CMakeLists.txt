waterline_core_module(geometry
  DEPS wl_common LIBS Eigen3::Eigen)
