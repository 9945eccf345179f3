# Saphira-style fuzzy behaviors on fuzzylite, the local perceptual space, and
# the behavior vocabulary the executor makes behaviors from.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)
find_package(nlohmann_json 3.10 REQUIRED)

add_library(tino_behaviors lps.cpp artifacts.cpp fuzzy_blender.cpp behaviors.cpp vocabulary.cpp standard_vocabulary.cpp
                           manifest_writer.cpp detect_light.cpp gripper.cpp sense_door_stereo.cpp)
target_include_directories(tino_behaviors PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime> $<INSTALL_INTERFACE:include/tino>)
target_link_libraries(tino_behaviors PUBLIC tino_executor tino_geometry tino_map PRIVATE PkgConfig::FUZZYLITE nlohmann_json::nlohmann_json)

# The stereo head behind behaviors/stereo_head.hpp: the only part of the
# behaviors that needs OpenCV (a library of its own: tino_behaviors stays free of it).
find_package(Threads REQUIRED)
add_library(tino_stereo_behaviors stereo_perception.cpp perception_thread.cpp)
target_link_libraries(tino_stereo_behaviors PUBLIC tino_behaviors tino_stereo Threads::Threads PRIVATE fmt::fmt)
