# tinoc --from-map (compiler/frommap): the office's KB and its Room12 plan,
# path costs, bad maps, and a generated building of 100 rooms.
tino_add_test(test_frommap
  SOURCES test_office.cpp test_bad_maps.cpp test_generated_building.cpp main.cpp
  LIBS tino_frommap tino_bench_generator fmt::fmt
  LABELS frommap)
add_dependencies(test_frommap tinoc)
target_compile_definitions(test_frommap PRIVATE TINOC_PATH="$<TARGET_FILE:tinoc>")

# A robot built from a generated building of 100 rooms, the way a user builds
# one: the map written by tino_ring_map, its KB by `tinoc --from-map`, the
# plan and activities by tino_add_activities, the program by tino_add_robot;
# the test runs that program against tino-sim on the same map (label mission).
set(ring_map ${CMAKE_CURRENT_BINARY_DIR}/ring100.map)
set(ring_kb ${CMAKE_CURRENT_BINARY_DIR}/ring100.kb)
add_custom_command(
  OUTPUT ${ring_map}
  COMMAND tino_ring_map 100 -o ${ring_map}
  DEPENDS tino_ring_map
  COMMENT "The map of a ring building of 100 rooms"
  VERBATIM)
add_custom_command(
  OUTPUT ${ring_kb}
  COMMAND tinoc --from-map ${ring_map} -o ${ring_kb}
  DEPENDS tinoc ${ring_map}
  COMMENT "tinoc --from-map: the KB of the 100-room ring"
  VERBATIM)
# Corridor28:Room100 is COND_PLAN_FOR_Room100; Corridor1:Room100, the whole
# top row from the map's RobotHome, COND_PLAN_FOR_Room100_2.
tino_add_activities(ring100_activities KB ${ring_kb} TASKS Corridor28:Room100 Corridor1:Room100 WEAK OPTIONS --map ${ring_map})
tino_add_robot(ring100-robot ACTIVITIES ring100_activities DEFAULT_MAP ${ring_map})

# The ring's plan in lock-step with the simulator, its cycles timed (the
# cost test and benchmarks/maps).
add_library(tino_ring_lockstep STATIC ring_lockstep.cpp)
target_include_directories(tino_ring_lockstep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(tino_ring_lockstep PUBLIC ring100_activities tino_robot_runtime tino_sim_core)

tino_add_test(test_frommap_robot
  SOURCES test_ring_robot.cpp test_ring_home.cpp test_big_maps.cpp main.cpp
  LIBS tino_ring_lockstep tino_bench_generator fmt::fmt
  LABELS mission frommap)
add_dependencies(test_frommap_robot ring100-robot)
target_compile_definitions(test_frommap_robot PRIVATE
  RING_MAP="${ring_map}" RING_ROBOT="$<TARGET_FILE:ring100-robot>")
