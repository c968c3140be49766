# GUI tests of the reconstruction front end (issues 4 and 5), real widgets under a real X
# server (Xvfb + Mesa) through the GUI flag:
# - test_parameter_panel: the panel generated from the parameter table and its undo;
# - test_reconstruction_view: the background ReconstructJob running core/pipeline on a
#   tiny simulated mission (stage re-use, cancel), reading the output files back
#   (occupancy.ply with probability), the rejected scans on the trajectory;
# - test_main_window_reconstruct: the main window's Reconstruct dock and Layers dock
#   (parameter edit -> Reconstruct -> layers, Cancel, threshold slider, layer check boxes).
set(_gui2_libs waterline_gui waterline::widgets wl_pipeline wl_occupancy wl_sim wl_io)
waterline_test(test_parameter_panel SOURCES test_parameter_panel.cpp
  LIBS waterline::widgets wl_pipeline LABELS gui2 GUI TIMEOUT 120)
waterline_test(test_reconstruction_view SOURCES test_reconstruction_view.cpp
  LIBS ${_gui2_libs} LABELS gui2 GUI TIMEOUT 300)
waterline_test(test_main_window_reconstruct SOURCES test_main_window_reconstruct.cpp
  LIBS ${_gui2_libs} waterline_resources LABELS gui2 GUI TIMEOUT 300)
add_dependencies(test_main_window_reconstruct waterline)  # the --reconstruct --screenshot process
