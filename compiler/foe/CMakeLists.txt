# The first-order extension (Fig. 6.2), its DOT/JSON views and the JSON reader.
find_package(nlohmann_json 3 REQUIRED)
add_library(tino_foe foe.cpp foe_output.cpp foe_reader.cpp)
target_include_directories(tino_foe PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(tino_foe PUBLIC tino_reasoner tino_diagnostics PRIVATE nlohmann_json::nlohmann_json)
tino_add_fuzzer(fuzz_foe_reader SOURCES fuzz_foe_reader.cpp LIBS tino_driver tino_planner)
