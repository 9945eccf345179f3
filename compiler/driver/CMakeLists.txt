# The tinoc driver: the stages after the reasoner (planning, explanations,
# dumps, output files), driver::Compilation for callers that run the whole
# pipeline as one object, and the executable.
add_library(tino_driver compilation.cpp planning.cpp explain_stage.cpp dump_stage.cpp output_files.cpp depfile.cpp)
target_include_directories(tino_driver PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(tino_driver PUBLIC tino_pipeline tino_frontend tino_kb tino_reasoner tino_foe tino_planner tino_explain)

add_executable(tinoc tinoc.cpp)
target_link_libraries(tinoc PRIVATE tino_driver tino_bindings tino_frommap tino_codegen tino_fond CLI11::CLI11)
