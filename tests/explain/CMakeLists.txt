find_package(nlohmann_json 3 REQUIRED)
tino_add_test(test_explain
  SOURCES test_provenance.cpp test_query.cpp test_explain_runs.cpp main.cpp
  LIBS tino_driver tino_explain nlohmann_json::nlohmann_json
  LABELS explain)
add_dependencies(test_explain tinoc)
target_compile_definitions(test_explain PRIVATE TINOC_PATH="$<TARGET_FILE:tinoc>")
