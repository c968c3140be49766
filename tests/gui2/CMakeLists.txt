# GUI tests of the reconstruction front end (issues 4 and 5): the parameter panel
# generated from the parameter table and its undo, the background ReconstructJob on a tiny
# simulated mission (stage re-use, cancel), and the occupancy / mesh / map / trajectory
# layers drawn in a viewport. Real X server (Xvfb + Mesa) through the GUI flag.
# ReconstructJob is compiled into the test from app/gui (the test does not link the whole
# waterline_gui library).
set(_gui2_libs waterline::widgets wl_pipeline wl_occupancy wl_surface wl_sim wl_mapping wl_io)
set(_gui2_job_sources ${PROJECT_SOURCE_DIR}/app/gui/reconstruct_job.cpp
                      ${PROJECT_SOURCE_DIR}/app/gui/reconstruct_job.hpp)
waterline_test(test_parameter_panel SOURCES test_parameter_panel.cpp
  LIBS ${_gui2_libs} LABELS gui2 GUI TIMEOUT 120)
waterline_test(test_reconstruction_view SOURCES test_reconstruction_view.cpp ${_gui2_job_sources}
  LIBS ${_gui2_libs} LABELS gui2 GUI TIMEOUT 600)
