# Localisation against the map: wall extraction, the filter, and PATROL in
# lock-step with the simulator's odometry errors against its truth.
# The surveillance plans are compiled in here for now; the package's
# tino_add_activities will provide them.
set(surveillance_generated ${PROJECT_SOURCE_DIR}/generated/surveillance/surveillance_activities.cpp)

add_library(tino_patrol_lockstep STATIC patrol.cpp error_plot.cpp ${surveillance_generated})
target_include_directories(tino_patrol_lockstep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests
  ${PROJECT_SOURCE_DIR}/generated/surveillance)
target_compile_definitions(tino_patrol_lockstep PRIVATE TINO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(tino_patrol_lockstep PUBLIC tino_robot_runtime tino_sim_core fmt::fmt)

tino_add_test(tino_localisation_tests
  SOURCES main.cpp test_units.cpp test_patrol.cpp
  LIBS tino_patrol_lockstep tino_localisation
  LABELS localisation)
