# Front end: source files, diagnostics, the AST, and the parser driver
# (includes, families) over the X3 grammar in grammars/kb.
add_library(tino_diagnostics source.cpp snippet.cpp diagnostics.cpp)
target_include_directories(tino_diagnostics PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(tino_diagnostics PUBLIC fmt::fmt)

# The AST is plain structs; header-only.
add_library(tino_ast INTERFACE)
target_include_directories(tino_ast INTERFACE ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(tino_ast INTERFACE tino_diagnostics Boost::headers)

# parse_kb_file / parse_kb_text / parse_concept_text, family expansion,
# includes, and the AST printer (`tinoc --emit ast`).
add_library(tino_frontend parse.cpp expand_families.cpp ast_printer.cpp)
target_include_directories(tino_frontend PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(tino_frontend PUBLIC tino_ast tino_diagnostics PRIVATE tino_kb_grammar fmt::fmt)

# Feeds arbitrary bytes to the parser (built only with -DTINO_FUZZ=ON).
tino_add_fuzzer(fuzz_kb_parser SOURCES fuzz_kb_parser.cpp LIBS tino_frontend)
