waterline_test(test_sim_geometry SOURCES test_sim_geometry.cpp LIBS wl_sim LABELS sim TIMEOUT 120)
waterline_test(test_sim_mission SOURCES test_sim_mission.cpp LIBS wl_sim LABELS sim TIMEOUT 300)
waterline_test(test_sim_sea SOURCES test_sim_sea.cpp LIBS wl_sim LABELS sim TIMEOUT 120)
