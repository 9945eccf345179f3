# What every runtime program shares and no library may own: the exit-code
# table (exit_code.hpp) and the signal handling (interrupts.hpp).
add_library(tino_program interrupts.cpp)
target_include_directories(tino_program PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime> $<INSTALL_INTERFACE:include/tino>)
