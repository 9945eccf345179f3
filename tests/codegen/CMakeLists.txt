# The thesis's published plans built by hand, shared with tests/generated and examples.
add_library(tino_thesis_plans STATIC thesis_plans.cpp)
target_include_directories(tino_thesis_plans PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(tino_thesis_plans PUBLIC tino_plan PRIVATE fmt::fmt)

find_package(nlohmann_json 3.10 REQUIRED)
tino_add_test(tino_codegen_tests
  SOURCES main.cpp names_test.cpp emit_test.cpp colbert_golden_test.cpp
  LIBS tino_codegen tino_thesis_plans nlohmann_json::nlohmann_json fmt::fmt
  LABELS codegen)
