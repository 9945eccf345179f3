# The on-robot runtime: the controller (LPS, blender, catalogue, executor per
# SIP cycle), the loop over a Pioneer link, and the tino-robot program.
add_library(tino_robot_runtime controller.cpp link_runner.cpp)
target_include_directories(tino_robot_runtime PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(tino_robot_runtime PUBLIC tino_behaviors tino_executor tino_localisation tino_pioneer)

# The program links the office KB's generated activities (generated/ is
# tinoc's output, compiled here rather than edited).
add_executable(tino-robot main.cpp ${PROJECT_SOURCE_DIR}/generated/office/office_activities.cpp)
target_include_directories(tino-robot PRIVATE ${PROJECT_SOURCE_DIR}/generated/office)
target_link_libraries(tino-robot PRIVATE tino_robot_runtime CLI11::CLI11)
