# tinoc --from-map: the KB of a building, written from its map (the thesis's
# "semi-automatic translation").
add_library(tino_frommap building.cpp names.cpp path_costs.cpp kb_writer.cpp from_map.cpp)
target_include_directories(tino_frommap PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(tino_frommap PUBLIC tino_driver PRIVATE tino_bindings tino_map tino_kb_grammar fmt::fmt)

# Feeds arbitrary bytes to --from-map as a map (built only with -DTINO_FUZZ=ON).
tino_add_fuzzer(fuzz_from_map SOURCES fuzz_from_map.cpp LIBS tino_frommap)
