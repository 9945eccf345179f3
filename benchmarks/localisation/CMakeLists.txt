# Needs the PATROL lock-step runner of tests/localisation (built with the tests).
if(TARGET tino_patrol_lockstep)
  add_executable(bench_localisation bench_localisation.cpp)
  target_link_libraries(bench_localisation PRIVATE tino_patrol_lockstep CLI11::CLI11)
endif()
