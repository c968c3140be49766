waterline_test(test_mapping SOURCES test_mapping.cpp LIBS wl_mapping LABELS core mapping TIMEOUT 300)
