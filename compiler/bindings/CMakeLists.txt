# tinoc's binding checks: the behavior vocabulary (manifests in the format of
# runtime/behaviors/standard.vocabulary.json), the standard manifest embedded
# at build time, and the check of a KB's bindings against it and a map.
find_package(nlohmann_json 3 REQUIRED)

set(standard_manifest ${PROJECT_SOURCE_DIR}/runtime/behaviors/standard.vocabulary.json)
set(embedded_manifest ${CMAKE_CURRENT_BINARY_DIR}/standard_vocabulary.cpp)
add_custom_command(
  OUTPUT ${embedded_manifest}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${standard_manifest} -DOUTPUT=${embedded_manifest}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_vocabulary.cmake
  DEPENDS ${standard_manifest} ${CMAKE_CURRENT_SOURCE_DIR}/embed_vocabulary.cmake
  COMMENT "Embedding the standard behavior vocabulary")

add_library(tino_bindings vocabulary.cpp vocabulary_loader.cpp located_map.cpp binding_check.cpp ${embedded_manifest})
target_include_directories(tino_bindings PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(tino_bindings PUBLIC tino_ast tino_diagnostics tino_map PRIVATE fmt::fmt nlohmann_json::nlohmann_json)

# Feeds arbitrary bytes to the manifest reader (built only with -DTINO_FUZZ=ON).
tino_add_fuzzer(fuzz_vocabulary_manifest SOURCES fuzz_vocabulary_manifest.cpp LIBS tino_bindings)
