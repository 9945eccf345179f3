# tino-sim: world, kinematics, sonar, the protocol's server side, and the
# program. Depends on the shared packet code and tino_map only, never on the link.
add_library(tino_sim_core
  world.cpp diff_drive.cpp sonar_model.cpp photocell.cpp gripper_model.cpp scenario.cpp recorder.cpp simulation.cpp
  protocol_session.cpp sim_server.cpp tcp_listener.cpp)
target_include_directories(tino_sim_core PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(tino_sim_core PUBLIC tino_pioneer_protocol tino_map Threads::Threads)

add_executable(tino-sim main.cpp)
target_link_libraries(tino-sim PRIVATE tino_sim_core tino_program CLI11::CLI11)

# libFuzzer (clang, -DTINO_FUZZ=ON): the simulator's decoding of client commands.
tino_add_fuzzer(fuzz_pioneer_server_decoder SOURCES fuzz_server_decoder.cpp LIBS tino_sim_core)

# The simulated stereo head and its frame stream (OpenCV): a library of its
# own, so that tino_sim_core and what links it stay free of OpenCV.
add_library(tino_sim_camera stereo_camera.cpp camera_stream.cpp)
target_link_libraries(tino_sim_camera PUBLIC tino_sim_core tino_stereo PRIVATE fmt::fmt)
target_link_libraries(tino-sim PRIVATE tino_sim_camera)
