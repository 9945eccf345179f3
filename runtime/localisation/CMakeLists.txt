# Localisation against the map: wall segments from the sonar echoes matched to
# the map's walls correct the odometric pose (an EKF), and the LPS follows.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(tino_localisation map_walls.cpp beam_model.cpp wall_extraction.cpp pose_filter.cpp distance_field.cpp relocaliser.cpp wall_ends.cpp edge_crossings.cpp along_recovery.cpp localiser.cpp)
target_include_directories(tino_localisation PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime> $<INSTALL_INTERFACE:include/tino>)
target_link_libraries(tino_localisation PUBLIC tino_behaviors tino_map tino_geometry Eigen3::Eigen)
