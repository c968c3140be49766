# waterline_report: the PDF inspection report (docs/cli.md "report"), shared by
# `waterline-cli report` and the GUI's File > Export Report. Qt's own PDF writer
# (QPdfWriter + QPainter, QtGui) and off-screen VTK pictures drawn with the widgets'
# layers; so it sits above widgets/, and waterline-cli links it (core stays Qt-free).
file(GLOB WATERLINE_REPORT_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
add_library(waterline_report STATIC ${WATERLINE_REPORT_SOURCES})
target_include_directories(waterline_report PUBLIC ${PROJECT_SOURCE_DIR})
find_package(X11 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS GLX)
target_link_libraries(waterline_report
  PUBLIC waterline::widgets wl_pipeline wl_project wl_occupancy wl_surface wl_io Qt6::Gui
  PRIVATE X11::X11 OpenGL::GLX ${WATERLINE_VTK_TARGETS})
waterline_target_defaults(waterline_report)
vtk_module_autoinit(TARGETS waterline_report MODULES ${WATERLINE_VTK_TARGETS})

# The commit the report names, refreshed at every build (only rewritten when it changes).
set(_commit_header ${CMAKE_CURRENT_BINARY_DIR}/generated/app/report/build_commit.hpp)
add_custom_target(waterline_commit_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${_commit_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/WaterlineCommit.cmake
  BYPRODUCTS ${_commit_header}
  COMMENT "" VERBATIM)
add_dependencies(waterline_report waterline_commit_header)
target_include_directories(waterline_report PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
