# The simulated stereo head (runtime/sim/stereo_camera, camera_stream), its
# frame stream and the FrameSource that reads it (runtime/stereo), and the
# stereo sensing behaviors run against the simulator's truth.
tino_add_test(tino_stereo_sim_tests
  SOURCES test_main.cpp test_render.cpp test_frame_stream.cpp test_calibration_render.cpp
  LIBS tino_sim_camera tino_stereo fmt::fmt
  LABELS stereo sim)
if(TINO_SANITIZE)
  target_compile_definitions(tino_stereo_sim_tests PRIVATE TINO_SANITIZED)
endif()

# SenseDoorStereo (and the stereo head behind it) against the simulator's truth, in lock-step.
tino_add_test(tino_stereo_behavior_tests
  SOURCES test_main.cpp test_sense_door_stereo.cpp test_detect_light_camera.cpp test_stereo_avoidance.cpp
          test_perception_thread.cpp
  LIBS tino_robot_runtime tino_stereo_behaviors tino_sim_camera fmt::fmt
  LABELS stereo sim behaviors)

# libFuzzer (clang, -DTINO_FUZZ=ON): the frame-stream decoder.
tino_add_fuzzer(fuzz_frame_stream SOURCES fuzz_frame_stream.cpp LIBS tino_stereo)
