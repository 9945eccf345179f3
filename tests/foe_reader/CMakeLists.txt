# The FOE JSON reader and `tinoc --from-foe`: plans replayed from a saved FOE.
tino_add_test(test_foe_reader
  SOURCES test_foe_reader.cpp test_from_foe.cpp main.cpp
  LIBS tino_driver tino_planner fmt::fmt
  LABELS foe_reader)
add_dependencies(test_foe_reader tinoc)
target_compile_definitions(test_foe_reader PRIVATE TINOC_PATH="$<TARGET_FILE:tinoc>")
