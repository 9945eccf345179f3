# What the benchmarks share beside the KB generators: measuring in a child
# process (peak memory of one measurement).
add_library(tino_bench_support child_process.cpp)
target_include_directories(tino_bench_support PUBLIC ${PROJECT_SOURCE_DIR}/benchmarks)
