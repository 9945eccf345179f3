# The KB model and elaboration (AST -> model): name resolution and the
# KB-level diagnostics.
add_library(tino_kb model.cpp elaborate.cpp resolve.cpp checks.cpp timeout.cpp)
target_include_directories(tino_kb PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(tino_kb PUBLIC tino_ast tino_diagnostics tino_geometry fmt::fmt)
