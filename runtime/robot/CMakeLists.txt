# The on-robot runtime: the controller (LPS, blender, behavior vocabulary,
# executor per SIP cycle), the loop over a Pioneer link, the program every
# robot shares (robot_program.hpp), and tino-robot.
add_library(tino_robot_runtime controller.cpp pioneer_adapter.cpp link_runner.cpp)
target_include_directories(tino_robot_runtime PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime> $<INSTALL_INTERFACE:include/tino>)
target_link_libraries(tino_robot_runtime PUBLIC tino_behaviors tino_executor tino_localisation tino_pioneer tino_program)

add_library(tino_robot_program robot_program.cpp robot_activities.cpp)
target_link_libraries(tino_robot_program PUBLIC tino_robot_runtime PRIVATE tino_replan tino_stereo_behaviors CLI11::CLI11 fmt::fmt)

# The thesis KBs whose bindings the standard vocabulary implements, compiled
# by tinoc at build time; tests and examples link them too. robocup's
# behaviors (Kick, LookForGoalie) are not a Pioneer's.
set(kb ${PROJECT_SOURCE_DIR}/kb)
# The office's goal Room12 from Corridor1, and the patrol's leg to Room13.
tino_add_activities(tino_office_activities KB ${kb}/office.kb TASKS Corridor1:Room12 Room12:Room13 WEAK)
tino_add_activities(tino_two_doors_activities KB ${kb}/two-doors.kb WEAK)
tino_add_activities(tino_two_doors_one_open_activities KB ${kb}/two-doors-one-open.kb WEAK)
tino_add_activities(tino_mail_activities KB ${kb}/mail.kb WEAK)
tino_add_activities(tino_surveillance_activities KB ${kb}/surveillance.kb WEAK)

# The office's plans first: `-a COND_PLAN_FOR_Room12` is the office's
# (`-a surveillance:COND_PLAN_FOR_Room12` the patrol's leg).
tino_add_robot(tino-robot
  ACTIVITIES tino_office_activities tino_two_doors_activities tino_two_doors_one_open_activities
             tino_mail_activities tino_surveillance_activities
  DEFAULT_MAP kb/office.map)
