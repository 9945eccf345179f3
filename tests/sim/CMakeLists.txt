tino_add_test(tino_sim_tests
  SOURCES test_map.cpp test_world.cpp test_server.cpp test_tools.cpp test_aria_interop.cpp test_lights_packages.cpp
  LIBS tino_sim_core LABELS sim)
# test_tools.cpp runs the programs.
add_dependencies(tino_sim_tests tino-sim tino-drive)

# DetectLight, PickUp and PutDown against the simulator, alone and in the
# mail and surveillance plans tinoc makes (tino_add_activities, runtime/robot).
tino_add_test(tino_sim_behavior_tests
  SOURCES test_behaviors_lockstep.cpp
  LIBS tino_robot_runtime tino_sim_core tino_mail_activities tino_surveillance_activities LABELS sim behaviors)
