# widgets/: reusable Qt6 widgets. The VTK viewport is our own QOpenGLWidget host around
# vtkGenericOpenGLRenderWindow (Debian's VTK Qt module is Qt5-only: docs/architecture.md), and
# the layers drawn in it (clouds, trajectories; occupancy and meshes join later).
file(GLOB WATERLINE_WIDGETS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
add_library(waterline_widgets STATIC ${WATERLINE_WIDGETS_SOURCES})
add_library(waterline::widgets ALIAS waterline_widgets)
target_include_directories(waterline_widgets PUBLIC ${PROJECT_SOURCE_DIR})
# Only the core modules the widgets use (not all of waterline::core): a smaller link
# closure, and no risk of a core module's PCL dependency dragging Debian's Qt5 VTK module
# into the GUI process. Later layers add their modules here (wl_occupancy, wl_pipeline...).
target_link_libraries(waterline_widgets
  PUBLIC wl_io wl_geometry wl_common Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets ${WATERLINE_VTK_TARGETS})
# The parameter panel is generated from core/pipeline's parameter table.
if(TARGET wl_pipeline)
  target_link_libraries(waterline_widgets PUBLIC wl_pipeline)
endif()
waterline_target_defaults(waterline_widgets)
# VTK object factories (vtkRenderer -> vtkOpenGLRenderer, mappers, interactor styles,
# FreeType text): without this VTK hands out abstract base objects that draw nothing.
vtk_module_autoinit(TARGETS waterline_widgets MODULES ${WATERLINE_VTK_TARGETS})
