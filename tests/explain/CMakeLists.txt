tino_add_test(test_explain
  SOURCES test_provenance.cpp test_query.cpp main.cpp
  LIBS tino_driver tino_explain
  LABELS compiler explain)
target_include_directories(test_explain PRIVATE ${PROJECT_SOURCE_DIR}/tests)
