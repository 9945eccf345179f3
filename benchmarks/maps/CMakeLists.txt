# Needs the 100-room ring's lock-step runner of tests/frommap (built with the tests).
if(TARGET tino_ring_lockstep)
  add_executable(bench_big_maps bench_big_maps.cpp)
  target_link_libraries(bench_big_maps PRIVATE tino_ring_lockstep tino_bench_generator tino_localisation CLI11::CLI11 fmt::fmt)
  target_compile_definitions(bench_big_maps PRIVATE RING_MAP="${CMAKE_BINARY_DIR}/tests/frommap/ring100.map")
  add_dependencies(bench_big_maps ring100_activities)
endif()
