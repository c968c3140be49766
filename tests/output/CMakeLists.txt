# What a terminal shows: third-party libraries' own prints are caught at the file
# descriptors and kept in a log (core/common/third_party_output.hpp).
waterline_test(test_third_party_output SOURCES test_third_party_output.cpp
  LIBS wl_common wl_occupancy LABELS core)
