# GUI tests: the real widgets under a real X server (Xvfb + Mesa), driven with QTest; they
# share tests/gui/gui_fixture.hpp and find widgets by object name.
# - test_parameter_panel: the panel generated from the parameter table and its undo;
# - test_main_window: opening a scan folder, the scan slider, colouring, undo, a bad file,
#   the translation, the icon and the `waterline --screenshot` process;
# - test_reconstruction_view: the background ReconstructJob running core/pipeline on a
#   tiny simulated mission (stage re-use, cancel), the output files read back, the
#   rejected scans on the trajectory;
# - test_main_window_reconstruct: the Reconstruct and Layers docks (parameter edit ->
#   Reconstruct -> layers, Cancel, threshold slider, layer check boxes), and
#   `waterline INPUT --reconstruct --screenshot`;
# - test_project_gui: project files: Save As, Open Recent, the title, unsaved changes,
#   autosave and recovery, damaged and version-0 files, `waterline PROJECT.wlproj`;
# - test_export_report: File > Export Report through its file dialog;
# - test_gui_export: File > Export (mesh, clouds, occupancy, trajectory) against
#   `waterline-cli export`, disabled entries, cancel, a failed export;
# - test_extrinsics_panel: the Extrinsics dock on a combined result: sliders re-project the
#   sonar layer (checked against the core Reprojector), undo, A/B, Apply and its history;
# - test_stage_status: each stage section up to date / stale (which edit) / running, only
#   the stale stages re-run, reset and undo, Auto-update;
# - test_measure: the Measure tool picking known mesh vertices and scan points (distance,
#   point, polyline), undo, the Measurements dock, the project round trip, the
#   characteristic lengths of a result;
# - test_result_view: `waterline RESULT_DIR --layers/--occupancy-threshold/--view/
#   --screenshot-viewport` (the docs figures), in-process and through the binary.
set(_gui_libs waterline_gui waterline::widgets waterline_resources wl_pipeline wl_occupancy
  wl_sim wl_io)
waterline_test(test_parameter_panel SOURCES test_parameter_panel.cpp
  LIBS waterline::widgets wl_pipeline LABELS gui GUI TIMEOUT 120)
waterline_test(test_main_window SOURCES test_main_window.cpp
  LIBS ${_gui_libs} LABELS gui GUI TIMEOUT 300)
waterline_test(test_reconstruction_view SOURCES test_reconstruction_view.cpp
  LIBS ${_gui_libs} LABELS gui GUI TIMEOUT 300)
waterline_test(test_main_window_reconstruct SOURCES test_main_window_reconstruct.cpp
  LIBS ${_gui_libs} LABELS gui GUI TIMEOUT 300)
# The stage status in the parameter panel, Reconstruct re-running only stale stages, and
# Auto-update.
waterline_test(test_stage_status SOURCES test_stage_status.cpp
  LIBS ${_gui_libs} LABELS gui GUI TIMEOUT 300)
waterline_test(test_result_view SOURCES test_result_view.cpp
  LIBS ${_gui_libs} LABELS gui GUI TIMEOUT 120)
# Project files in the window: save, reopen, the modified state, autosave and recovery.
waterline_test(test_project_gui SOURCES test_project_gui.cpp
  LIBS ${_gui_libs} wl_project LABELS gui project GUI TIMEOUT 300)
# The Extrinsics dock: live re-projection of a combined result's sonar, undo, A/B, Apply.
waterline_test(test_extrinsics_panel SOURCES test_extrinsics_panel.cpp
  LIBS ${_gui_libs} LABELS gui sonar GUI TIMEOUT 300)
# File > Export Report: the PDF report of the result shown.
waterline_test(test_export_report SOURCES test_export_report.cpp
  LIBS ${_gui_libs} LABELS gui report GUI TIMEOUT 300)
# File > Export: each output through the menu and dialog, compared with waterline-cli's.
waterline_test(test_gui_export SOURCES test_gui_export.cpp
  LIBS ${_gui_libs} LABELS gui GUI TIMEOUT 300)
add_dependencies(test_gui_export waterline-cli)
# The tests that run the waterline binary, and the .qm the translation test loads.
foreach(_t test_main_window test_main_window_reconstruct test_result_view test_project_gui)
  add_dependencies(${_t} waterline)
endforeach()
add_dependencies(test_main_window waterline_lrelease)
add_dependencies(test_parameter_panel waterline_lrelease)
# The Measure tool: picking known points, distance / point / polyline, undo, the dock,
# saved and reopened with the project.
waterline_test(test_measure SOURCES test_measure.cpp
  LIBS ${_gui_libs} wl_project LABELS gui project GUI TIMEOUT 300)
