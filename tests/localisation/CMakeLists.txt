# Localisation against the map: wall extraction, the filter, and PATROL in
# lock-step with the simulator's odometry errors against its truth.
# The surveillance plans are tinoc's (tino_add_activities, runtime/robot).
add_library(tino_patrol_lockstep STATIC patrol.cpp error_plot.cpp)
target_include_directories(tino_patrol_lockstep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(tino_patrol_lockstep PRIVATE TINO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(tino_patrol_lockstep PUBLIC tino_robot_runtime tino_sim_core tino_surveillance_activities fmt::fmt)

tino_add_test(tino_localisation_tests
  SOURCES main.cpp test_units.cpp test_edges.cpp test_relocaliser.cpp test_patrol.cpp
  LIBS tino_patrol_lockstep tino_localisation
  LABELS localisation)
