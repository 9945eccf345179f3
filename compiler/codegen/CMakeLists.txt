# The code generators: plans -> C++ activities, Colbert, DOT, JSON, listing.
find_package(nlohmann_json 3.10 REQUIRED)
add_library(tino_codegen names.cpp plan_walk.cpp cpp_emitter.cpp colbert_emitter.cpp dot_emitter.cpp json_emitter.cpp
  knowledge_emitter.cpp)
target_include_directories(tino_codegen PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(tino_codegen PUBLIC tino_plan PRIVATE tino_geometry fmt::fmt nlohmann_json::nlohmann_json)
