waterline_test(test_mapping SOURCES test_mapping.cpp LIBS wl_mapping LABELS core mapping TIMEOUT 300)
waterline_test(test_along_track SOURCES test_along_track.cpp LIBS wl_pipeline wl_sim
               LABELS core mapping TIMEOUT 300)
waterline_test(test_tracking SOURCES test_tracking.cpp LIBS wl_pipeline wl_sim Qt6::Core
               LABELS core mapping TIMEOUT 600)
add_dependencies(test_tracking waterline-cli)
