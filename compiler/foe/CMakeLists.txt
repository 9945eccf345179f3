# The first-order extension (Fig. 6.2) and its DOT/JSON views.
find_package(nlohmann_json 3 REQUIRED)
add_library(tino_foe foe.cpp foe_output.cpp)
target_include_directories(tino_foe PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(tino_foe PUBLIC tino_reasoner PRIVATE nlohmann_json::nlohmann_json)
