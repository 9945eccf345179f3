tino_add_test(tino_sim_tests SOURCES test_map.cpp test_world.cpp test_server.cpp LIBS tino_sim_core LABELS sim)
