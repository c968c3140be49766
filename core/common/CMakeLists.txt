configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/common/version.hpp @ONLY)
waterline_core_module(common
  LIBS Eigen3::Eigen TBB::tbb)
target_include_directories(wl_common PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
