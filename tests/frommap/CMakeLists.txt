# tinoc --from-map (compiler/frommap): the office's KB and its Room12 plan,
# path costs, bad maps, and a generated building of 100 rooms.
tino_add_test(test_frommap
  SOURCES test_office.cpp test_bad_maps.cpp test_generated_building.cpp main.cpp
  LIBS tino_frommap tino_bench_generator fmt::fmt
  LABELS frommap)
add_dependencies(test_frommap tinoc)
target_compile_definitions(test_frommap PRIVATE TINOC_PATH="$<TARGET_FILE:tinoc>")
