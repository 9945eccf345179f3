# Generators of benchmark KBs, shared by the FOE and planner benchmarks.
add_library(tino_bench_generator office_building.cpp)
target_include_directories(tino_bench_generator PUBLIC ${PROJECT_SOURCE_DIR}/benchmarks)
target_link_libraries(tino_bench_generator PUBLIC fmt::fmt)
