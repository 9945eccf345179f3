# Saphira-style fuzzy behaviors on fuzzylite, the local perceptual space, and
# the catalogue the executor makes behaviors from.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)

add_library(tino_behaviors lps.cpp artifacts.cpp fuzzy_blender.cpp behaviors.cpp catalogue.cpp
  detect_light.cpp gripper.cpp)
target_include_directories(tino_behaviors PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(tino_behaviors PUBLIC tino_executor tino_map tino_pioneer PRIVATE PkgConfig::FUZZYLITE)
