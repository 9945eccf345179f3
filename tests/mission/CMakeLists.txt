# The behaviors in lock-step with the simulator, and the generated office plan
# driving the simulated robot over the real link (label mission).
# The office's activities are tinoc's, built by tino_add_activities (runtime/robot).
find_package(nlohmann_json 3.10 REQUIRED)
tino_add_test(tino_behaviors_tests
  SOURCES main.cpp test_units.cpp test_vocabulary.cpp test_lockstep.cpp test_sense_door.cpp
  LIBS tino_robot_runtime tino_sim_core tino_office_activities nlohmann_json::nlohmann_json
  LABELS behaviors)

# The thesis's missions over the link (mission.hpp): office Room12 and
# Room13, PATROL and LIGHTS_PATROL (examples/patrol), the mail delivery.
# The office KB with the doors sensed by stereo (tests/data/office_stereo.kb).
tino_add_activities(tino_office_stereo_activities KB ${PROJECT_SOURCE_DIR}/tests/data/office_stereo.kb TASKS Corridor1:Room12 WEAK)
tino_add_test(tino_mission_tests
  SOURCES main.cpp mission.cpp test_mission.cpp test_room13.cpp test_surveillance.cpp test_mail.cpp
          test_stereo_missions.cpp
  LIBS tino_robot_runtime tino_sim_core tino_sim_camera tino_stereo_behaviors tino_office_activities
       tino_office_stereo_activities tino_mail_activities tino_patrol fmt::fmt
  LABELS mission)
# Each case runs a few to twenty seconds (more under ASan): a generous limit,
# set on the cases doctest_discover_tests found (their list is defined by the
# file it generates, read just before this one).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/mission_timeouts.cmake
  "if(DEFINED tino_mission_tests_TESTS)\n  set_tests_properties(\${tino_mission_tests_TESTS} PROPERTIES TIMEOUT 240)\nendif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/mission_timeouts.cmake)

tino_add_test(tino_robot_tool_tests
  SOURCES main.cpp test_robot_tool.cpp
  LIBS tino_sim_core
  LABELS mission)
add_dependencies(tino_robot_tool_tests tino-robot)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/robot_tool_timeouts.cmake
  "if(DEFINED tino_robot_tool_tests_TESTS)\n  set_tests_properties(\${tino_robot_tool_tests_TESTS} PROPERTIES TIMEOUT 240)\nendif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/robot_tool_timeouts.cmake)

# A tino_add_robot program with the stereo KB, and its --camera option on
# tino-sim's camera stream.
tino_add_robot(tino-stereo-robot ACTIVITIES tino_office_stereo_activities DEFAULT_MAP ${PROJECT_SOURCE_DIR}/kb/office.map)
tino_add_test(tino_robot_camera_tests
  SOURCES main.cpp test_robot_camera.cpp
  LIBS tino_sim_camera tino_stereo
  LABELS mission stereo)
add_dependencies(tino_robot_camera_tests tino-stereo-robot)
