# Decoding speed of packet captures (core/capture): the whole path from the file to
# frames (pcap records, UDP, the Velodyne / Ouster decoder, frame assembly) on a
# synthetic HDL-64E S2 capture with a db.xml of non-trivial corrections and on the real
# captures of ../shared/data, against each sensor's own packet rate.
waterline_bench(bench_capture SOURCES bench_capture.cpp LIBS wl_capture CLI11::CLI11)
target_compile_definitions(bench_capture PRIVATE WATERLINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
