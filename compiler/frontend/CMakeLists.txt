# Front end: source files, diagnostics, the AST, and the parser driver
# (includes, families) over the X3 grammar in grammars/kb.
add_library(tino_diagnostics source.cpp diagnostics.cpp)
target_include_directories(tino_diagnostics PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(tino_diagnostics PUBLIC fmt::fmt)

# The AST is plain structs; header-only.
add_library(tino_ast INTERFACE)
target_include_directories(tino_ast INTERFACE ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(tino_ast INTERFACE tino_diagnostics Boost::headers)
