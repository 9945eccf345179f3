# Golden diagnostic tests: one folder per case, one driver (golden_test.cpp).
tino_add_test(test_diagnostics SOURCES golden_test.cpp main.cpp LIBS fmt::fmt LABELS diagnostics)
add_dependencies(test_diagnostics tinoc)
target_compile_definitions(test_diagnostics PRIVATE TINOC_PATH="$<TARGET_FILE:tinoc>")
