# sim_render: docs/images/sim-<scene>.png, a simulated mission's merged cloud (truth
# poses) next to its truth mesh, rendered offscreen with VTK (run under xvfb-run -a).
waterline_bench(sim_render SOURCES sim_render.cpp LIBS wl_sim wl_io ${WATERLINE_VTK_TARGETS})
vtk_module_autoinit(TARGETS sim_render MODULES ${WATERLINE_VTK_TARGETS})
# sim_bench: LiDAR ray casting peers (Embree rtcIntersect16 packets vs rtcIntersect1)
# on the jetty scene, JSON results.
waterline_bench(sim_bench SOURCES sim_bench.cpp LIBS wl_sim wl_io)
