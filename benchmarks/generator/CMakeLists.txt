# Generators of benchmark KBs, shared by the FOE and planner benchmarks.
add_library(tino_bench_generator office_building.cpp ring_building.cpp)
target_include_directories(tino_bench_generator PUBLIC ${PROJECT_SOURCE_DIR}/benchmarks)
target_link_libraries(tino_bench_generator PUBLIC fmt::fmt)

# The generated ring buildings' maps, for tinoc --from-map (docs/from-map.md).
add_executable(tino_ring_map write_ring_map.cpp)
target_link_libraries(tino_ring_map PRIVATE tino_bench_generator CLI11::CLI11 fmt::fmt)
