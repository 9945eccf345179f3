# Plan monitoring and replanning on board against the simulator's truth
# (docs/replanning.md; label mission): the office's Room12 plan with Door4
# closing after it was sensed open, the lab building with a corridor blocked
# (round it, and with no way left), a pose disturbed mid-run, and tino-robot's
# exit code and reason when no plan is left.
tino_add_activities(tino_replan_lab_loop_activities KB lab-loop.kb WEAK)

find_package(nlohmann_json 3.10 REQUIRED)
tino_add_test(tino_replan_tests
  SOURCES main.cpp test_knowledge.cpp test_onboard_planner.cpp test_replan_missions.cpp test_relocalise_mission.cpp test_robot_replan.cpp
  LIBS tino_robot_runtime tino_replan tino_knowledge tino_codegen tino_plan tino_sim_core tino_office_activities tino_replan_lab_loop_activities
       nlohmann_json::nlohmann_json
  LABELS mission)
add_dependencies(tino_replan_tests tino-robot tino-sim)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/replan_timeouts.cmake
  "if(DEFINED tino_replan_tests_TESTS)\n  set_tests_properties(\${tino_replan_tests_TESTS} PROPERTIES TIMEOUT 240)\nendif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/replan_timeouts.cmake)
