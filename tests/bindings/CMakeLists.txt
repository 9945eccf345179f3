# tinoc's binding checks (compiler/bindings): manifests, the check of a KB's
# bindings against the vocabulary and a map, and tinoc's --vocabulary/--map.
tino_add_test(test_bindings
  SOURCES test_vocabulary.cpp test_binding_check.cpp test_tinoc_bindings.cpp main.cpp
  LIBS tino_bindings tino_frontend fmt::fmt
  LABELS bindings)
add_dependencies(test_bindings tinoc)
target_compile_definitions(test_bindings PRIVATE TINOC_PATH="$<TARGET_FILE:tinoc>")
