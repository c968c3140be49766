# Reading a 1M-point binary PCD / binary_compressed PCD / binary PLY: our readers next to
# PCL's (pcl::io::loadPCDFile, pcl::io::loadPLYFile) in the same run.
# libpcl_io.so is linked by file (its target drags Qt5 in; docs/architecture.md).
waterline_bench(bench_io SOURCES bench_io.cpp LIBS wl_io ${PCL_IO_LIBRARY} pcl_common CLI11::CLI11)
target_include_directories(bench_io SYSTEM PRIVATE ${WATERLINE_PCL_INCLUDE_DIRS})
target_compile_definitions(bench_io PRIVATE WATERLINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
