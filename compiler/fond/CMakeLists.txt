# tinoc --emit fond-pddl: the knowledge-level model as a FOND PDDL domain and
# problem (docs/fond-pddl.md).
add_library(tino_fond horn_model.cpp effects.cpp forgetting.cpp world_facts.cpp fond_model.cpp families.cpp typed_layout.cpp pddl_text.cpp fond_pddl.cpp)
target_include_directories(tino_fond PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(tino_fond PUBLIC tino_reasoner tino_foe tino_planner PRIVATE fmt::fmt)
