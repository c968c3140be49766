waterline_test(test_parameters SOURCES test_parameters.cpp LIBS wl_pipeline LABELS core pipeline)
waterline_test(test_pipeline SOURCES test_pipeline.cpp LIBS wl_pipeline LABELS core pipeline TIMEOUT 600)
