# core/eval: every metric on cases with a known answer (docs/metrics.md), and the
# `evaluate` command end to end on a hand-made mission.
waterline_test(test_eval_trajectory SOURCES test_trajectory_error.cpp LIBS wl_eval LABELS eval)
waterline_test(test_eval_surface SOURCES test_surface_metrics.cpp LIBS wl_eval LABELS eval)
waterline_test(test_eval_lengths SOURCES test_characteristic_lengths.cpp LIBS wl_eval LABELS eval)
waterline_test(test_eval_cli SOURCES test_evaluate_cli.cpp LIBS wl_eval nlohmann_json::nlohmann_json LABELS eval cli)
# The end-to-end test runs the real executable.
add_dependencies(test_eval_cli waterline-cli)
waterline_test(test_eval_observed SOURCES test_observed_surface.cpp LIBS wl_eval LABELS eval)
