# waterline: the GUI. Everything but main.cpp is the library waterline_gui, which the GUI
# tests (tests/gui) drive directly.
set(_gui_sources
  change_value_command.hpp demo_source.cpp demo_source.hpp extrinsics_panel.cpp extrinsics_panel.hpp
  layers_panel.cpp layers_panel.hpp
  language.cpp language.hpp main_window.cpp main_window.hpp measure_tool.cpp measure_tool.hpp
  measurements.cpp measurements.hpp measurements_panel.cpp measurements_panel.hpp preferences_dialog.cpp preferences_dialog.hpp
  project_document.cpp project_document.hpp project_session.cpp project_session.hpp
  project_view.cpp project_view.hpp reconstruct_job.cpp reconstruct_job.hpp
  reconstruct_panel.cpp reconstruct_panel.hpp reconstruction_layers.cpp reconstruction_layers.hpp
  reconstruction_result.cpp reconstruction_result.hpp refine_job.cpp refine_job.hpp report_export.cpp report_export.hpp
  result_export_menu.cpp result_export_menu.hpp
  result_view.cpp result_view.hpp scan_cloud_cache.cpp scan_cloud_cache.hpp
  scan_panel.cpp scan_panel.hpp screenshot.cpp screenshot.hpp session_lock.cpp session_lock.hpp
  stage_status.cpp stage_status.hpp view_screenshot.cpp view_screenshot.hpp
  view_parameters.hpp)
add_library(waterline_gui STATIC ${_gui_sources})
target_include_directories(waterline_gui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(waterline_gui PUBLIC waterline::widgets waterline_report wl_export wl_io wl_pipeline wl_project Qt6::Widgets)
target_compile_definitions(waterline_gui PRIVATE WATERLINE_DATA_DIR="${WATERLINE_DATA_DIR}")
waterline_target_defaults(waterline_gui)

add_executable(waterline main.cpp)
target_link_libraries(waterline PRIVATE waterline_gui waterline_resources)
waterline_target_defaults(waterline)
set_target_properties(waterline PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS waterline RUNTIME DESTINATION bin)

# Translations: lupdate scans the GUI and widget sources (target waterline_lupdate /
# update_translations); the .qm files are embedded under :/i18n.
get_target_property(_widget_sources waterline_widgets SOURCES)
qt_add_translations(waterline
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/waterline_de.ts
  SOURCES ${_gui_sources} main.cpp ${_widget_sources}
  RESOURCE_PREFIX /i18n)
