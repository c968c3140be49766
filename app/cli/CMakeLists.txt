# waterline-cli: one file per sub-command (cmd_<name>.cpp), each registering itself
# with the command registry, so adding a sub-command touches no shared file.
file(GLOB WATERLINE_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_library(waterline_cli_support STATIC command_registry.cpp terminal_progress.cpp)
target_include_directories(waterline_cli_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(waterline_cli_support PUBLIC waterline::core CLI11::CLI11 nlohmann_json::nlohmann_json)
waterline_target_defaults(waterline_cli_support)

add_executable(waterline-cli main.cpp info_capture.cpp ${WATERLINE_CLI_COMMANDS})
# waterline_report (QtGui, VTK) for the report sub-command; the others use core only.
target_link_libraries(waterline-cli PRIVATE waterline_cli_support waterline_report)
waterline_target_defaults(waterline-cli)
set_target_properties(waterline-cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS waterline-cli RUNTIME DESTINATION bin)
