find_package(nlohmann_json 3 REQUIRED)
tino_add_test(test_compiler
  SOURCES test_elaboration.cpp test_reasoner.cpp test_foe.cpp test_planner.cpp test_relevance.cpp test_tinoc.cpp test_tinoc_runs.cpp main.cpp
  LIBS tino_driver tino_codegen tino_thesis_plans tino_bench_generator nlohmann_json::nlohmann_json
  LABELS compiler)
add_dependencies(test_compiler tinoc)
target_compile_definitions(test_compiler PRIVATE TINOC_PATH="$<TARGET_FILE:tinoc>")
