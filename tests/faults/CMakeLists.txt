# Faults (issue 10 §6): tino-robot, as a user runs it, on an in-process
# tino-sim through a proxy that damages 1% of the bytes both ways, when the
# simulator falls silent, and on Ctrl-C; each outcome read in the simulator's
# truth. Labels faults and mission.
tino_add_test(tino_faults_tests
  SOURCES main.cpp test_faults.cpp ${PROJECT_SOURCE_DIR}/tests/support/fault_proxy.cpp
  LIBS tino_sim_core tino_program
  LABELS faults mission)
add_dependencies(tino_faults_tests tino-robot)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/faults_timeouts.cmake
  "if(DEFINED tino_faults_tests_TESTS)\n  set_tests_properties(\${tino_faults_tests_TESTS} PROPERTIES TIMEOUT 240)\nendif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/faults_timeouts.cmake)
