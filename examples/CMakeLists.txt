# The surveillance examples of the thesis's section 8.2 (PATROL, LIGHTS_PATROL),
# written by hand over the plans tinoc makes of kb/surveillance.kb at build
# time (tino_add_activities, as a user's project would). The same code is also
# built and tested against a fixture emitted from the thesis's plans built by
# hand (tests/generated), so that it cannot drift from the published plans.
# examples/lab is a user's own project outside this tree (docs/package.md).
find_package(CLI11 REQUIRED)

# tino_add_patrol(<suffix> <label> <library of surveillance activities>)
function(tino_add_patrol suffix label activities)
  add_library(tino_patrol${suffix} STATIC ${CMAKE_CURRENT_SOURCE_DIR}/patrol/patrol.cpp)
  target_include_directories(tino_patrol${suffix} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(tino_patrol${suffix} PRIVATE -Wall -Wextra -Werror)
  target_link_libraries(tino_patrol${suffix} PUBLIC ${activities} tino_activity PRIVATE fmt::fmt)
  if(BUILD_TESTING)
    tino_add_test(tino_patrol${suffix}_tests
      SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/patrol/test_main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/patrol/patrol_test.cpp
      LIBS tino_patrol${suffix} fmt::fmt
      LABELS examples)
    target_compile_definitions(tino_patrol${suffix}_tests PRIVATE TINO_PATROL_VARIANT="${label}")
  endif()
endfunction()

# tino_surveillance_activities: tinoc's surveillance plans, made by
# tino_add_activities in runtime/robot (tino-robot knows them too).
tino_add_patrol("" "tinoc surveillance" tino_surveillance_activities)
add_executable(tino-patrol patrol/run_patrol.cpp)
target_link_libraries(tino-patrol PRIVATE tino_patrol CLI11::CLI11 fmt::fmt)

if(BUILD_TESTING AND TARGET tino_emit_thesis_fixture)
  set(fixture_root ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
  set(folder ${fixture_root}/surveillance)
  add_custom_command(
    OUTPUT ${folder}/surveillance_activities.hpp ${folder}/surveillance_activities.cpp ${folder}/surveillance_plans.json
    COMMAND tino_emit_thesis_fixture ${fixture_root} surveillance
    DEPENDS tino_emit_thesis_fixture
    COMMENT "Emitting the thesis fixture surveillance for the examples")
  add_library(tino_surveillance_fixture_activities STATIC ${folder}/surveillance_activities.cpp)
  target_include_directories(tino_surveillance_fixture_activities PUBLIC ${folder})
  target_link_libraries(tino_surveillance_fixture_activities PUBLIC tino_activity)
  tino_add_patrol(_fixture "fixture surveillance" tino_surveillance_fixture_activities)
  add_executable(tino-patrol-fixture patrol/run_patrol.cpp)
  target_link_libraries(tino-patrol-fixture PRIVATE tino_patrol_fixture CLI11::CLI11 fmt::fmt)
endif()
