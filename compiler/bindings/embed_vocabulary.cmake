# cmake -DINPUT=<manifest.json> -DOUTPUT=<file.cpp> -P embed_vocabulary.cmake
# Writes a C++ source that holds the standard vocabulary manifest as text,
# so that an installed tinoc checks bindings without reading any file.
file(READ ${INPUT} text)
set(delimiter "tino_manifest")  # at most 16 characters
string(FIND "${text}" ")${delimiter}\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw string delimiter `)${delimiter}\"`")
endif()
file(WRITE ${OUTPUT}.tmp
  "// Generated from runtime/behaviors/standard.vocabulary.json by embed_vocabulary.cmake: do not edit.\n"
  "#include \"bindings/standard_vocabulary.hpp\"\n\n"
  "namespace tino::bindings {\n\n"
  "std::string_view standard_vocabulary_json() {\n"
  "  static constexpr std::string_view text = R\"${delimiter}(${text})${delimiter}\";\n"
  "  return text;\n"
  "}\n\n"
  "}  // namespace tino::bindings\n")
# Only touch the output when it changes, so that nothing recompiles needlessly.
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUTPUT}.tmp)
