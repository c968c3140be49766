# core/capture tests: the pcap / pcapng reader and UDP layer on hand-built captures, the
# Velodyne and Ouster decoders on the real captures of ../shared/data and on packets
# built from the manuals, and waterline-cli info on captures. Every test_*.cpp here is
# one test executable.
file(GLOB _capture_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(_src ${_capture_tests})
  get_filename_component(_t ${_src} NAME_WE)
  waterline_test(${_t} SOURCES ${_src} capture_test_util.hpp LIBS wl_capture wl_registration
                 LABELS capture TIMEOUT 300)
endforeach()
foreach(_cli_test test_cli_info_capture test_cli_reconstruct_capture)
  if(TARGET ${_cli_test})
    add_dependencies(${_cli_test} waterline-cli)
  endif()
endforeach()
