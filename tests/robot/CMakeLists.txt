# The robot as the behaviors see it, without a simulator or a generated plan:
# the Pioneer adapter (robot/pioneer_adapter.hpp) and the LPS on a
# hardware-neutral RobotState (label behaviors).
tino_add_test(tino_robot_state_tests
  SOURCES main.cpp test_pioneer_adapter.cpp test_lps_state.cpp
  LIBS tino_robot_runtime
  LABELS behaviors)
