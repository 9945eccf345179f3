# The typed stages of tinoc's pipeline (source -> AST -> model -> reasoner ->
# FOE), each built once from the one before; the driver strings them together.
add_library(tino_pipeline session.cpp parsed_kb.cpp elaborated_kb.cpp reasoned_kb.cpp extension.cpp)
target_include_directories(tino_pipeline PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(tino_pipeline PUBLIC tino_frontend tino_kb tino_reasoner tino_foe tino_explain fmt::fmt)
