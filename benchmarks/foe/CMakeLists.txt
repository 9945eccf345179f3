add_executable(bench_foe bench_foe.cpp)
target_link_libraries(bench_foe PRIVATE tino_driver tino_bench_generator tino_bench_support CLI11::CLI11)
