# tino_map: the 2D-Map world format and Tino's corridor, room and door objects.
# Used by tino-sim and, later, by the runtime's local perceptual space.
add_library(tino_map map.cpp tokens.cpp segment_grid.cpp)
target_include_directories(tino_map PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime> $<INSTALL_INTERFACE:include/tino>)
target_link_libraries(tino_map PUBLIC tino_geometry fmt::fmt)

# libFuzzer (clang, -DTINO_FUZZ=ON): the map reader on any bytes.
tino_add_fuzzer(fuzz_map_reader SOURCES fuzz_map_reader.cpp LIBS tino_map)
