# The activity API (Colbert-like coroutines), the registry of activities by
# name, and the executor over a scripted world.
add_library(tino_activity activity.cpp board.cpp control.cpp registry.cpp scripted_executor.cpp)
target_include_directories(tino_activity PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime> $<INSTALL_INTERFACE:include/tino>)
target_link_libraries(tino_activity PUBLIC fmt::fmt PRIVATE tino_geometry)
