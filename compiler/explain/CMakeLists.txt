# Explanations: why a state knows what it knows (provenance recomputed for the
# states asked about, never during planning), why an action is or is not
# executable, and their rendering as trees with source locations.
add_library(tino_explain replay.cpp derivation.cpp render.cpp query.cpp report.cpp)
target_include_directories(tino_explain PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(tino_explain PUBLIC tino_reasoner tino_diagnostics fmt::fmt)
