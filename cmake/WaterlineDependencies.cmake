# All third-party dependencies, found once. Targets are linked explicitly: never use
# ${PCL_LIBRARIES} or ${VTK_LIBRARIES}, which drag Debian's Qt5 VTK module in
# (docs/architecture.md, "Build facts").
# Qt6 for widgets, app and the QtTest-based test suite (never for core/).
# Found first: VTK/PCL would otherwise define Qt5's versionless Qt:: targets.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Test LinguistTools)
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
set(CMAKE_AUTOUIC OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nanoflann REQUIRED)
find_package(octomap REQUIRED)
find_package(embree 3 REQUIRED)

# VTK first, with only the modules we use, and the list saved before PCL re-finds VTK.
find_package(VTK 9 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor CommonTransforms FiltersCore FiltersSources
  FiltersGeneral InteractionStyle InteractionWidgets RenderingCore RenderingOpenGL2
  RenderingFreeType RenderingAnnotation RenderingLOD IOImage IOPLY)
set(WATERLINE_VTK_TARGETS
  VTK::CommonCore VTK::CommonDataModel VTK::CommonColor VTK::CommonTransforms
  VTK::FiltersCore VTK::FiltersSources VTK::FiltersGeneral VTK::InteractionStyle
  VTK::InteractionWidgets VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::RenderingAnnotation VTK::RenderingLOD VTK::IOImage VTK::IOPLY)

find_package(PCL 1.13 REQUIRED COMPONENTS common io kdtree search filters registration features surface)
# PCL's imported targets list the whole VTK umbrella, GUISupportQt (Qt5) included, in
# their interface: anything linking pcl_io or pcl_surface would load Qt5 next to our Qt6
# and crash. The PCL libraries themselves need no Qt, so strip those entries once here.
foreach(_t ${PCL_LIBRARIES})
  if(TARGET ${_t})
    get_target_property(_libs ${_t} INTERFACE_LINK_LIBRARIES)
    if(_libs)
      list(FILTER _libs EXCLUDE REGEX "GUISupportQt|Qt5|Qt::")
      set_target_properties(${_t} PROPERTIES INTERFACE_LINK_LIBRARIES "${_libs}")
    endif()
  endif()
endforeach()
# Explicit PCL targets (include dirs come with PCL_INCLUDE_DIRS).
set(WATERLINE_PCL_INCLUDE_DIRS ${PCL_INCLUDE_DIRS})
foreach(_c common io kdtree search filters registration features surface octree sample_consensus)
  if(TARGET pcl_${_c})
    list(APPEND WATERLINE_PCL_TARGETS pcl_${_c})
  endif()
endforeach()

find_package(CGAL REQUIRED)


