# bench_sonar_detection: every sonar echo detector of core/sonar scored on simulated
# missions against truth/sonar_echoes.bin and on a synthetic set with known echoes
# (per-beam precision and recall, false alarms per cell, time per ping), JSON and a
# markdown table (docs/sonar.md "Detection").
waterline_bench(bench_sonar_detection SOURCES bench_sonar_detection.cpp synthetic_set.cpp
  LIBS wl_sonar wl_io CLI11::CLI11)

# bench_calibration: the sonar-to-LiDAR calibration from random starts 10 cm and 3 degrees
# off the true extrinsics, on combined results of simulated missions (docs/sonar.md
# "Calibration"): error, sigma, observability and 3-sigma coverage per parameter.
waterline_bench(bench_calibration SOURCES bench_calibration.cpp
  LIBS wl_pipeline CLI11::CLI11)

# sonar_fan_figure: one Oculus ping as a fan with each detector's detections, one panel
# per detector (docs/sonar.md "Real Oculus ping", docs/figures/oculus_ping_detections.png).
waterline_bench(sonar_fan_figure SOURCES sonar_fan_figure.cpp sonar_fan.cpp
  LIBS wl_sonar Qt6::Gui CLI11::CLI11)
