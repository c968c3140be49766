# core/ must stay free of Qt: no Qt header included under core/, and no Qt library in
# the link closure of the core targets (docs/architecture.md habit 14).
add_executable(core_link_probe core_link_probe.cpp)
target_link_libraries(core_link_probe PRIVATE waterline::core)
add_test(NAME core_has_no_qt_headers
  COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_qt_headers.cmake)
add_test(NAME core_links_no_qt
  COMMAND ${CMAKE_COMMAND} -DPROBE=$<TARGET_FILE:core_link_probe> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_qt_libs.cmake)
set_tests_properties(core_has_no_qt_headers core_links_no_qt PROPERTIES LABELS architecture)
# Every C++ source keeps .clang-format's format (clang-format-14 --dry-run -Werror).
add_test(NAME source_format
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
set_tests_properties(source_format PROPERTIES LABELS architecture)
