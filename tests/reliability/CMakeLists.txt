# Fault injection (disk full, read-only folder, a save killed at random moments) on every
# writer of an output, the stage cache's damage detection and cancellation at every
# stage, and byte-identical results whatever the thread count (docs/reliability.md).
waterline_test(test_fault_injection SOURCES test_fault_injection.cpp
  LIBS wl_project wl_pipeline wl_occupancy wl_mapping wl_io LABELS core io reliability TIMEOUT 120)
waterline_test(test_cache_faults SOURCES test_cache_faults.cpp
  LIBS wl_pipeline wl_io LABELS core pipeline reliability TIMEOUT 300)
waterline_test(test_determinism SOURCES test_determinism.cpp
  LIBS wl_sim Qt6::Core LABELS cli pipeline reliability TIMEOUT 300)
add_dependencies(test_determinism waterline-cli)
