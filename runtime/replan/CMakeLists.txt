# Plan monitoring and replanning on board (docs/replanning.md). The robot
# program carries its KB and plans with the compiler's own planner: this
# library holds the objects of the compiler's libraries it needs, so that an
# installed robot program links one more library and no compiler headers.
find_package(nlohmann_json 3.10 REQUIRED)
set(tino_onboard_compiler tino_diagnostics tino_frontend tino_kb_grammar tino_kb tino_reasoner tino_foe tino_planner tino_explain tino_pipeline tino_driver)
set(tino_onboard_objects "")
foreach(library IN LISTS tino_onboard_compiler)
  list(APPEND tino_onboard_objects $<TARGET_OBJECTS:${library}>)
endforeach()
add_library(tino_replan onboard_planner.cpp replanner.cpp ${tino_onboard_objects})
target_include_directories(tino_replan
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime> $<INSTALL_INTERFACE:include/tino>
  PRIVATE ${PROJECT_SOURCE_DIR}/compiler ${PROJECT_SOURCE_DIR}/grammars)
target_link_libraries(tino_replan PUBLIC tino_activity tino_knowledge
  PRIVATE fmt::fmt Boost::headers nlohmann_json::nlohmann_json)
add_dependencies(tino_replan ${tino_onboard_compiler})
