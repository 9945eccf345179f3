# RobotExecutor with fake behaviors; the generated office plan against them.
tino_add_test(tino_executor_tests
  SOURCES main.cpp test_robot_executor.cpp test_office_plans.cpp
  LIBS tino_executor tino_office_activities
  LABELS executor)
