tino_add_test(tino_activity_tests SOURCES main.cpp activity_test.cpp control_test.cpp registry_test.cpp
              LIBS tino_activity tino_executor LABELS activity)
