# The KA state: what the robot knows while it runs, in the KB's terms
# (docs/replanning.md).
add_library(tino_knowledge place_concepts.cpp knowledge_state.cpp)
target_include_directories(tino_knowledge PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime> $<INSTALL_INTERFACE:include/tino>)
target_link_libraries(tino_knowledge PUBLIC tino_map PRIVATE tino_behaviors fmt::fmt)
