# bench_tuning: the Extrinsics dock's slider move -> re-projected sonar -> redrawn 3-D view,
# in the real window (Xvfb + Mesa), on a combined result (docs/user-guide.md "Tuning the
# sonar extrinsics"; issue 14 asks under 100 ms on the demo mission).
waterline_bench(bench_tuning SOURCES bench_tuning.cpp
  LIBS waterline_gui waterline_resources CLI11::CLI11)
