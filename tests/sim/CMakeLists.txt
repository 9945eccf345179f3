tino_add_test(tino_sim_tests SOURCES test_map.cpp test_world.cpp test_server.cpp test_tools.cpp LIBS tino_sim_core LABELS sim)
# test_tools.cpp runs the programs.
add_dependencies(tino_sim_tests tino-sim tino-drive)
