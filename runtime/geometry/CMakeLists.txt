# The runtime's one Pose, Point, angle normalisation, unit conversions and
# cycle time (header only).
add_library(tino_geometry INTERFACE)
target_include_directories(tino_geometry INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime> $<INSTALL_INTERFACE:include/tino>)
