# tino-drive: the user's check of a robot or simulator (link, state, motion script).
add_library(tino_drive_script script.cpp)
target_include_directories(tino_drive_script PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(tino_drive_script PUBLIC fmt::fmt)

add_executable(tino-drive main.cpp)
target_link_libraries(tino-drive PRIVATE tino_geometry tino_pioneer tino_program tino_drive_script CLI11::CLI11)
