# core/common: progress of phased jobs, and third-party libraries' own prints caught at
# the file descriptors and kept in a log (third_party_output.hpp).
waterline_test(test_third_party_output SOURCES test_third_party_output.cpp
  LIBS wl_common wl_occupancy LABELS core)
waterline_test(test_phased_progress SOURCES test_phased_progress.cpp
  LIBS wl_common LABELS core)
