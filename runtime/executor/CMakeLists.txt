# The on-robot executor: Colbert's cycle over behaviors made by a catalogue.
add_library(tino_executor robot_executor.cpp)
target_include_directories(tino_executor PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime> $<INSTALL_INTERFACE:include/tino>)
target_link_libraries(tino_executor PUBLIC tino_activity PRIVATE tino_geometry)
