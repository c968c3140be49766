# fuzz/: one libFuzzer target per reader of outside data (docs/reliability.md).
# wl_fuzz_entries, the entry points that feed bytes to the readers, is built in every
# configuration: the regression suite (tests/fuzz) runs the saved inputs through it with
# the ordinary compiler. The fuzzers themselves need clang's libFuzzer: WATERLINE_FUZZ
# (the `fuzz` preset: clang-14, ASan + UBSan + coverage on every library).
add_library(wl_fuzz_entries STATIC entries/reader_entries.cpp entries/reader_entries.hpp)
target_include_directories(wl_fuzz_entries PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wl_fuzz_entries PUBLIC wl_io wl_sonar wl_occupancy wl_capture wl_project)
set_target_properties(wl_fuzz_entries PROPERTIES AUTOMOC OFF AUTORCC OFF AUTOUIC OFF)
waterline_target_defaults(wl_fuzz_entries)

if(WATERLINE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "WATERLINE_FUZZ needs clang (libFuzzer): use the `fuzz` preset")
  endif()
  add_executable(fuzz_make_seeds make_seeds.cpp)
  target_link_libraries(fuzz_make_seeds PRIVATE wl_fuzz_entries)
  set_target_properties(fuzz_make_seeds PROPERTIES AUTOMOC OFF AUTORCC OFF AUTOUIC OFF)
  waterline_target_defaults(fuzz_make_seeds)
  add_custom_target(fuzzers)
  add_dependencies(fuzzers fuzz_make_seeds)
  foreach(_t pcd lzf ply_cloud ply_mesh ply_stream occupancy_ply kitti_bin tum json mission
          project sonar_pgm oculus aris pcap velodyne_db_xml)
    add_executable(fuzz_${_t} fuzz_target.cpp)
    target_compile_definitions(fuzz_${_t} PRIVATE WL_FUZZ_TARGET="${_t}")
    target_link_libraries(fuzz_${_t} PRIVATE wl_fuzz_entries)
    target_link_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${_t} PROPERTIES AUTOMOC OFF AUTORCC OFF AUTOUIC OFF)
    waterline_target_defaults(fuzz_${_t})
    add_dependencies(fuzzers fuzz_${_t})
  endforeach()
endif()
