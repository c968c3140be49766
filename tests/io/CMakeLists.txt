# core/io tests: every reader against the real files in ../shared/data, PCL as the
# reference reader/writer, round trips, and bad input (docs/formats.md).
# libpcl_io.so is linked by file: the pcl_io target's interface drags Debian's Qt5 VTK
# module in (docs/architecture.md, "Build facts"); the library itself links no Qt.
foreach(_t test_pcd test_ply test_kitti_tum_pgm test_mission test_scan_sequence)
  waterline_test(${_t} SOURCES ${_t}.cpp io_test_util.hpp LIBS wl_io ${PCL_IO_LIBRARY} pcl_common LABELS io)
  target_include_directories(${_t} SYSTEM PRIVATE ${WATERLINE_PCL_INCLUDE_DIRS})
endforeach()

waterline_test(test_cli_info SOURCES test_cli_info.cpp LIBS wl_io ${PCL_IO_LIBRARY} pcl_common LABELS io cli)
target_include_directories(test_cli_info SYSTEM PRIVATE ${WATERLINE_PCL_INCLUDE_DIRS})
add_dependencies(test_cli_info waterline-cli)

waterline_test(test_las SOURCES test_las.cpp las_test_reader.hpp LIBS wl_io LABELS io)

waterline_test(test_cli_export SOURCES test_cli_export.cpp las_test_reader.hpp
  LIBS wl_io wl_occupancy ${PCL_IO_LIBRARY} pcl_common LABELS io cli)
target_include_directories(test_cli_export SYSTEM PRIVATE ${WATERLINE_PCL_INCLUDE_DIRS})
add_dependencies(test_cli_export waterline-cli)
