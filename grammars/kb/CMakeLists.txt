# The KB language's Spirit X3 grammar. Concept expressions and statements are
# instantiated in separate translation units because X3 compiles slowly; only
# the .cpp files include the *_def.hpp headers.
add_library(tino_kb_grammar
  concept_grammar.cpp
  statement_grammar.cpp
  syntax_errors.cpp)
target_include_directories(tino_kb_grammar PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tino_kb_grammar PUBLIC tino_ast tino_diagnostics fmt::fmt)
