# `waterline RESULT_DIR --layers/--occupancy-threshold/--view/--screenshot-viewport` (the
# docs figures): the result-view options applied in-process to the real MainWindow
# on a synthetic grid and on a pipeline result of a 3 s simulated jetty, and the binary.
waterline_test(test_result_view SOURCES test_result_view.cpp
  LIBS waterline_gui waterline::widgets waterline_resources wl_pipeline wl_occupancy wl_sim wl_io
  LABELS gui2 GUI TIMEOUT 120)
add_dependencies(test_result_view waterline)  # the command-line cases run the binary
