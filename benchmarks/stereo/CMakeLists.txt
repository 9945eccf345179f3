add_executable(bench_stereo_multires bench_multires.cpp)
target_link_libraries(bench_stereo_multires PRIVATE tino_stereo fmt::fmt)
target_compile_definitions(bench_stereo_multires PRIVATE TINO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
