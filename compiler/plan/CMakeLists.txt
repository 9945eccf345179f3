# The conditional plan as the planner hands it to the code generators
# (plan.hpp: plain structs, header-only).
add_library(tino_plan INTERFACE)
target_include_directories(tino_plan INTERFACE ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(tino_plan INTERFACE fmt::fmt)
