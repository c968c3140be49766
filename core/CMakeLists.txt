# core/: plain C++20 + Eigen + PCL + OctoMap + CGAL + oneTBB + Embree. Never Qt.
# One static library per module (core/<module>/CMakeLists.txt), all gathered in the
# interface target waterline::core. A module declares itself with:
#   waterline_core_module(<name> [SOURCES a.cpp ...] [DEPS wl_geometry ...] [LIBS Eigen3::Eigen ...])
# Without SOURCES, every .cpp file of core/<name>/ is compiled.
set(WATERLINE_CORE_MODULES "" CACHE INTERNAL "")

function(waterline_core_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LIBS;PRIVATE_LIBS" ${ARGN})
  set(target wl_${name})
  if(NOT ARG_SOURCES)
    # Default: every .cpp of the module's folder, so adding a file touches no CMakeLists.
    file(GLOB ARG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  endif()
  add_library(${target} STATIC ${ARG_SOURCES})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC ${ARG_DEPS} ${ARG_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  set_target_properties(${target} PROPERTIES AUTOMOC OFF AUTORCC OFF)
  waterline_target_defaults(${target})
  set_property(GLOBAL APPEND PROPERTY WATERLINE_CORE_MODULE_TARGETS ${target})
endfunction()

# Module order matters only for CMake target visibility: lower layers first.
set(_modules common geometry spatial io capture registration mapping occupancy surface sonar sim eval pipeline project export)
foreach(_m ${_modules})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_m}/CMakeLists.txt)
    add_subdirectory(${_m})
  endif()
endforeach()

get_property(_targets GLOBAL PROPERTY WATERLINE_CORE_MODULE_TARGETS)
add_library(waterline_core INTERFACE)
add_library(waterline::core ALIAS waterline_core)
target_link_libraries(waterline_core INTERFACE ${_targets})
