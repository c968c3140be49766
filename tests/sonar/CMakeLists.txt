# core/sonar tests: the ping model, the readers against the real Oculus and ARIS files
# in ../shared/data, the detectors against the simulator's echo truth, the geometry.
# Every test_*.cpp here is one test executable.
file(GLOB _sonar_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(_src ${_sonar_tests})
  get_filename_component(_t ${_src} NAME_WE)
  waterline_test(${_t} SOURCES ${_src} LIBS wl_sonar wl_sim LABELS sonar TIMEOUT 300)
endforeach()
# The fan drawing of the sonar_fan_figure bench tool, built into its test (Qt Gui for
# QImage/QPainter).
if(TARGET test_sonar_fan)
  target_sources(test_sonar_fan PRIVATE ${PROJECT_SOURCE_DIR}/bench/sonar/sonar_fan.cpp)
  target_link_libraries(test_sonar_fan PRIVATE Qt6::Gui)
endif()
