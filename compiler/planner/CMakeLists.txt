# Conditional plan extraction over the (lazily built) FOE, and validation.
add_library(tino_planner world_model.cpp planner.cpp conditional_plan.cpp)
target_include_directories(tino_planner PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(tino_planner PUBLIC tino_foe tino_reasoner)
